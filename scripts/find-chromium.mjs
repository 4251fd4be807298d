// Finds a Chromium binary for the browser tests (TOOLCHAIN.md: never `npx playwright install`).
// Order: $CHROMIUM_PATH, Debian's /usr/bin/chromium, Playwright's own browser. As root on
// Debian it installs Debian's chromium when none is found; otherwise it exits with one line.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const DEBIAN_CHROMIUM = '/usr/bin/chromium';

/** Playwright's bundled Chromium path when that file exists, else null. */
async function playwrightChromium() {
  try {
    const { chromium } = await import('playwright-core');
    const path = chromium.executablePath();
    return path && existsSync(path) ? path : null;
  } catch {
    return null;
  }
}

/**
 * Resolves the Chromium executable to launch. Installs Debian's chromium (apt-get, output
 * inherited) when running as root on Debian and none is found; exits the process with one
 * line naming what to install otherwise.
 * @returns {Promise<string>} an absolute path to an existing Chromium binary
 */
export async function findChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (existsSync(DEBIAN_CHROMIUM)) return DEBIAN_CHROMIUM;
  const bundled = await playwrightChromium();
  if (bundled) return bundled;
  const isRootOnDebian = existsSync('/etc/debian_version') && typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRootOnDebian) {
    console.log('adapt-web: no Chromium found; installing Debian chromium (apt-get install -y chromium)');
    execSync('apt-get update && apt-get install -y chromium', { stdio: 'inherit', env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
    if (existsSync(DEBIAN_CHROMIUM)) return DEBIAN_CHROMIUM;
  }
  console.error("adapt-web: no Chromium found; install Debian's chromium (apt-get install chromium) or set CHROMIUM_PATH");
  process.exit(1);
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  console.log(await findChromium());
}
