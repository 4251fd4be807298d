// Screenshots the demo page at a fixed simulated time, for looking at it by eye:
//   npx vite build && npx vite preview --port 4173 --strictPort &
//   node scripts/screenshot-demo.mjs [--out /tmp/demo.png] [--frames 90] [--url http://localhost:4173] [--param name=value ...]
// It drives the page's `?test` hook (DESIGN.md section 9), so the image is reproducible.
import { chromium } from 'playwright-core';
import { parseArgs } from 'node:util';
import { findChromium } from './find-chromium.mjs';

const { values } = parseArgs({
  options: {
    out: { type: 'string', default: '/tmp/demo.png' },
    frames: { type: 'string', default: '90' },
    url: { type: 'string', default: 'http://localhost:4173' },
    param: { type: 'string', multiple: true, default: [] },
    page: { type: 'boolean', default: false },
  },
});
const params = values.param.map((p) => {
  const [name, value] = p.split('=');
  return [name, Number(value)];
});

const browser = await chromium.launch({
  executablePath: await findChromium(),
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await browser.newPage({ viewport: { width: 720, height: 400 } });
  page.on('pageerror', (error) => console.error(`page error: ${error.message}`));
  await page.goto(`${values.url}/?test`);
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt.ready);
  await page.evaluate((list) => { for (const [name, value] of list) window.__adapt.setParam(name, value); }, params);
  await page.evaluate((n) => window.__adapt.step(n), Number(values.frames));
  const target = values.page ? page : page.locator('#viewer');
  await target.screenshot({ path: values.out });
  const info = await page.evaluate(() => ({ frame: window.__adapt.frame(), time: window.__adapt.time(), hash: window.__adapt.hash() }));
  console.log(`${values.out}: frame ${info.frame}, t ${info.time.toFixed(3)} s, pose hash ${info.hash}`);
} finally {
  await browser.close();
}
