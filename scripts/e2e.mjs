// `npm run test:e2e`: finds Chromium, then runs the Playwright specs in e2e/ with it.
// Extra arguments are forwarded: `npm run test:e2e -- --update-snapshots`.
import { spawnSync } from 'node:child_process';
import { findChromium } from './find-chromium.mjs';

const chromiumPath = await findChromium();
const result = spawnSync('npx', ['playwright', 'test', ...process.argv.slice(2)], {
  stdio: 'inherit',
  env: { ...process.env, CHROMIUM_PATH: chromiumPath },
});
if (result.error) {
  console.error(`adapt-web: could not run playwright: ${result.error.message}`);
  process.exit(1);
}
process.exit(result.status ?? 1);
