import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import type { EmbeddedTestHook } from '../src/runtime/embed/test-hook.ts';
import { encodeSceneLink } from '../src/runtime/links/index.ts';

/**
 * The scene page in headless Chromium: the plaza scene gives the golden pose hash after 600
 * frames in one thread and with pose workers (the same hash Node gives:
 * tests/runtime/workers/split-world.test.ts); a share link runs the scene it carries; an
 * invalid scene is refused with its JSON paths and runs nothing; a scene naming assets on
 * another origin waits for the user's yes.
 */
const GOLDEN = JSON.parse(readFileSync('tests/runtime/workers/golden-hash.json', 'utf8')) as { frames: number; hash: string };

async function open(page: Page, query: string, hash = ''): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(`/scene.html?test&${query}${hash}`);
  await page.waitForFunction(() => window.__adapt !== undefined);
  return errors;
}
const hex = (page: Page) => page.evaluate(async () => (await window.__adapt!.hash()).toString(16).padStart(8, '0'));

test.describe('scene page', () => {
  for (const workers of [0, 2]) {
    test(`plaza: the golden hash after ${GOLDEN.frames} frames with ${workers} pose workers`, async ({ page }) => {
      test.setTimeout(240_000);
      const errors = await open(page, `workers=${workers}`);
      await page.evaluate(() => window.__adapt!.ready);
      expect(await page.evaluate(() => window.__adapt!.mode?.())).toBe(workers === 0 ? 'main' : 'shared');
      for (let f = 0; f < GOLDEN.frames; f += 100) await page.evaluate(() => window.__adapt!.step(100));
      expect(await page.evaluate(() => window.__adapt!.frame())).toBe(GOLDEN.frames);
      expect(await hex(page)).toBe(GOLDEN.hash);
      expect(errors).toEqual([]);
    });
  }

  test('plaza at frame 240 (screenshot)', async ({ page }) => {
    const errors = await open(page, 'workers=0');
    await page.evaluate(() => window.__adapt!.ready);
    await page.evaluate(() => window.__adapt!.step(240));
    expect(errors).toEqual([]);
    await expect(page.locator('#viewer')).toHaveScreenshot('plaza-240.png');
  });

  test('plaza at frame 195: the ball in flight toward cat (screenshot)', async ({ page }) => {
    const errors = await open(page, 'workers=0');
    await page.evaluate(() => window.__adapt!.ready);
    await page.evaluate(() => window.__adapt!.step(195));
    expect(errors).toEqual([]);
    await expect(page.locator('#viewer')).toHaveScreenshot('plaza-ball-195.png');
  });

  test('a share link runs the scene it carries', async ({ page }) => {
    const text = readFileSync('public/assets/scenes/conversation.json', 'utf8');
    const errors = await open(page, 'workers=0', `#${encodeSceneLink(text)}`);
    await page.evaluate(() => window.__adapt!.ready);
    await expect(page.locator('#title')).toHaveText('Conversation (Figure 7)');
    await page.evaluate(() => window.__adapt!.step(60));
    expect(await page.evaluate(() => window.__adapt!.frame())).toBe(60);
    // the page's own link carries the same scene
    await page.getByRole('button', { name: 'Share link' }).click();
    const link = await page.locator('#link').inputValue();
    expect(link).toContain('#scene=1.');
    expect(errors).toEqual([]);
  });

  test('an invalid scene is refused with its JSON paths, and nothing runs', async ({ page }) => {
    const doc = JSON.parse(readFileSync('public/assets/scenes/conversation.json', 'utf8')) as { characters: Record<string, unknown>[] };
    doc.characters[1].colour = 'red';
    await open(page, 'workers=0', `#${encodeSceneLink(JSON.stringify(doc))}`);
    await expect(page.locator('#status')).toHaveText(/refused/);
    await expect(page.locator('#diagnostics li')).toHaveText(['$.characters[1].colour: unknown field "colour" (scene/unknown-field)']);
    expect(await page.evaluate(() => window.__adapt!.ready.then(() => 'ran', () => 'refused'))).toBe('refused');
  });

  test('a broken link says why', async ({ page }) => {
    await open(page, 'workers=0', '#scene=1.@@@');
    await expect(page.locator('#status')).toHaveText(/base64url/);
  });

  test('assets on another origin are fetched only after the user agrees', async ({ page }) => {
    const doc = JSON.parse(readFileSync('public/assets/scenes/conversation.json', 'utf8')) as { environment: Record<string, unknown> };
    doc.environment.meshes = [{ src: 'https://assets.example.org/level.obj' }];
    const requests: string[] = [];
    page.on('request', (r) => requests.push(r.url()));
    await open(page, 'workers=0', `#${encodeSceneLink(JSON.stringify(doc))}`);
    await expect(page.locator('#consent')).toBeVisible();
    await expect(page.locator('#consent-origins')).toHaveText('https://assets.example.org');
    await page.getByRole('button', { name: 'Don\'t' }).click();
    await expect(page.locator('#status')).toHaveText(/Not run/);
    expect(requests.filter((u) => u.includes('assets.example.org'))).toEqual([]);
  });
});

test('without cross-origin isolation the page falls back to one thread and says so, with the same hash', async ({ page }) => {
  // serve the page without the two isolation headers, as a host that cannot send them would
  await page.route('**/scene.html*', async (route) => {
    const response = await route.fetch();
    const headers = { ...response.headers() };
    delete headers['cross-origin-opener-policy'];
    delete headers['cross-origin-embedder-policy'];
    await route.fulfill({ response, headers });
  });
  const errors = await open(page, 'workers=2');
  await page.evaluate(() => window.__adapt!.ready);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(false);
  expect(await page.evaluate(() => window.__adapt!.mode?.())).toBe('main');
  await expect(page.locator('#status')).toHaveText(/not cross-origin isolated/);
  await page.evaluate(() => window.__adapt!.step(120));
  const isolated = await page.context().newPage();
  await open(isolated, 'workers=2');
  await isolated.evaluate(() => window.__adapt!.ready);
  expect(await isolated.evaluate(() => window.__adapt!.mode?.())).toBe('shared');
  await isolated.evaluate(() => window.__adapt!.step(120));
  expect(await hex(page)).toBe(await hex(isolated));
  expect(errors).toEqual([]);
});

test('a pose worker that dies in the browser is restarted, and the hash is still golden', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = await open(page, 'workers=2&workerTimeout=3000');
  await page.evaluate(() => window.__adapt!.ready);
  const diagnostics: string[] = [];
  await page.evaluate(() => { (window as unknown as { __diags: string[] }).__diags = []; (window.__adapt as EmbeddedTestHook).world()?.on('diagnostic', (n) => (window as unknown as { __diags: string[] }).__diags.push(n.diagnostic.code)); });
  for (let f = 0; f < 300; f += 100) await page.evaluate(() => window.__adapt!.step(100));
  // a pose worker blocks in Atomics.wait, so nothing can run in it from outside: the
  // simulation worker terminates it (fault injection), as a crash would, without telling the pool
  expect(await page.evaluate(() => (window.__adapt as EmbeddedTestHook).world()?.killPoseWorker(1))).toBe(true);
  for (let f = 300; f < GOLDEN.frames; f += 100) await page.evaluate(() => window.__adapt!.step(100));
  expect(await hex(page)).toBe(GOLDEN.hash);
  diagnostics.push(...await page.evaluate(() => (window as unknown as { __diags: string[] }).__diags));
  expect(diagnostics).toEqual(['runtime/worker-restarted']);
  expect(errors).toEqual([]);
});
