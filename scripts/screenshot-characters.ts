// Screenshots of the built-in characters from headless Chromium, for docs/images and for
// looking at them by eye. Starts a Vite dev server on characters.html (nothing else), then
// renders one fixed frame per shot:
//   node --import tsx scripts/screenshot-characters.ts [--out docs/images] [--shot NAME=QUERY ...]
// Without --shot it writes the standard set: every variant, the T-pose, close-ups, and a
// walk, a sit and a wave posed through the built-in clips.
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';

// find-chromium.mjs has no type declarations; a non-literal specifier keeps tsc from asking.
const FIND_CHROMIUM = './find-chromium.mjs';
const { findChromium } = (await import(FIND_CHROMIUM)) as { findChromium: () => Promise<string> };

const { values } = parseArgs({
  options: {
    out: { type: 'string', default: 'docs/images' },
    shot: { type: 'string', multiple: true, default: [] },
  },
});

/** name -> query string of characters.html. */
const STANDARD: Record<string, string> = {
  'humanoid-variants': 'pose=clip:idle&time=0',
  'humanoid-tpose': 'pose=rest&view=wide&spacing=2&w=1600&h=400',
  'humanoid-head': 'pose=clip:idle&only=maya&view=head&w=480&h=400',
  'humanoid-hand': 'pose=rest&only=alex&view=hand&w=480&h=400',
  'humanoid-feet': 'pose=clip:idle&only=alex&view=foot&w=480&h=400',
  'humanoid-walk': 'pose=clip:walk&only=alex&phases=4&spacing=0.95&view=strip&w=1000&h=440',
  'humanoid-sit': 'pose=clip:sit-idle&time=1&seat=1&view=quarter&w=1200&h=480',
  'humanoid-wave': 'pose=clip:idle%2Bwave&time=0.9',
};

const shots: [string, string][] = values.shot.length > 0
  ? values.shot.map((s) => { const i = s.indexOf('='); return [s.slice(0, i), s.slice(i + 1)] as [string, string]; })
  : Object.entries(STANDARD);

await mkdir(values.out, { recursive: true });
const server = await createServer({ logLevel: 'error', server: { port: 5190, strictPort: false } });
await server.listen();
const base = server.resolvedUrls?.local[0] ?? 'http://localhost:5190/';
const browser = await chromium.launch({
  executablePath: await findChromium(),
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  for (const [name, query] of shots) {
    const page = await browser.newPage({ viewport: { width: 1600, height: 1000 } });
    page.on('pageerror', (error) => console.error(`${name}: page error: ${error.message}`));
    await page.goto(`${base}characters.html?${query}`);
    await page.waitForFunction(() => document.body.dataset.ready === '1' || document.body.dataset.error !== undefined, null, { timeout: 60_000 });
    const error = await page.evaluate(() => document.body.dataset.error);
    if (error !== undefined) {
      console.error(`${name}: ${error}`);
    } else {
      const path = join(values.out, `${name}.png`);
      await page.locator('#viewer').screenshot({ path });
      console.log(path);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
