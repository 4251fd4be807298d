import { execFileSync } from 'node:child_process';
import { expect, test, type Page } from '@playwright/test';

/**
 * The embedding examples (examples/embed, served with the isolation headers on port 4174):
 * the plain page with no build step (`<adapt-scene>` from dist/lib/adapt-web.js) and the
 * React page both run the conversation scene in shared mode and give Node's pose hash for
 * the same frames; unmounting the React scene frees everything: its workers are gone, the
 * three.js renderer holds no geometry or texture, and no WebAssembly object is live (checked
 * in one thread, where the pose arena, the navmesh and a ragdoll's physics world are live
 * before).
 */
const BASE = 'http://localhost:4174';

/** Node's hash of the conversation scene after `frames` frames (npm run scenario). */
function nodeHash(frames: number): string {
  const out = execFileSync(process.execPath, ['--import', 'tsx', 'scripts/scenario.ts', 'public/assets/scenes/conversation.json', '--frames', String(frames), '--hash'], { encoding: 'utf8' });
  return out.trim().split('\n').at(-1) as string;
}
const hex = (page: Page) => page.evaluate(async () => (await window.__adapt!.hash()).toString(16).padStart(8, '0'));

async function open(page: Page, path: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(`${BASE}${path}`);
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt!.ready);
  return errors;
}

test.describe('embedding examples', () => {
  test('the plain page (no build step) runs the scene in shared mode with Node\'s hash', async ({ page }) => {
    const errors = await open(page, '/examples/embed/plain.html?test');
    expect(await page.evaluate(() => window.__adapt!.mode?.())).toBe('shared');
    await page.evaluate(() => window.__adapt!.step(120));
    expect(await hex(page)).toBe(nodeHash(120));
    await expect(page.locator('#mode')).toHaveText(/pose workers/);
    expect(errors).toEqual([]);
  });

  test('the React page runs it too, and unmounting frees workers, GPU and WebAssembly objects', async ({ page }) => {
    const errors = await open(page, '/dist/examples/react/index.html?test');
    expect(await page.evaluate(() => window.__adapt!.mode?.())).toBe('shared');
    await page.evaluate(() => window.__adapt!.step(60));
    expect(await hex(page)).toBe(nodeHash(60));
    const live = await page.evaluate(() => (window as unknown as { __example: { world(): { resources(): unknown } } }).__example.world().resources());
    expect(live).toMatchObject({ workers: 4 }); // the simulation worker, two pose workers, a spare
    expect((live as { gpu: { geometries: number } }).gpu.geometries).toBeGreaterThan(0);
    await expect.poll(() => page.workers().length).toBeGreaterThanOrEqual(1);
    await page.getByRole('button', { name: 'Remove' }).click();
    const after = await page.evaluate(() => (window as unknown as { __example: { world(): { resources(): unknown } } }).__example.world().resources());
    expect(after).toEqual({ workers: 0, gpu: { geometries: 0, textures: 0 }, wasm: { poseArenas: 0, ragdollWorlds: 0, recastObjects: 0 } });
    await expect.poll(() => page.workers().length, { timeout: 10_000 }).toBe(0);
    expect(errors).toEqual([]);
  });

  test('in one thread (workers: 0) the WebAssembly objects are real, and dispose frees them', async ({ page }) => {
    const errors = await open(page, '/dist/examples/react/index.html?test&scene=plaza&workers=0');
    expect(await page.evaluate(() => window.__adapt!.mode?.())).toBe('main');
    await page.evaluate(() => window.__adapt!.step(200)); // the ball hits cat at 3 s: a ragdoll acts
    type R = { workers: number; wasm: { poseArenas: number; ragdollWorlds: number; recastObjects: number }; gpu: { geometries: number } };
    const live = await page.evaluate(() => (window as unknown as { __example: { world(): { resources(): unknown } } }).__example.world().resources()) as R;
    expect(live.workers).toBe(0);
    expect(live.wasm.poseArenas).toBe(1);
    expect(live.wasm.ragdollWorlds).toBe(1);
    expect(live.wasm.recastObjects).toBeGreaterThan(0);
    expect(live.gpu.geometries).toBeGreaterThan(0);
    await page.getByRole('button', { name: 'Remove' }).click();
    const after = await page.evaluate(() => (window as unknown as { __example: { world(): { resources(): unknown } } }).__example.world().resources());
    expect(after).toEqual({ workers: 0, gpu: { geometries: 0, textures: 0 }, wasm: { poseArenas: 0, ragdollWorlds: 0, recastObjects: 0 } });
    expect(errors).toEqual([]);
  });
});
