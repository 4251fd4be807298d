import { expect, test, type Page } from '@playwright/test';

/** Opens the choreographers page on one solo with the test hook and waits until it is drawn. */
async function open(page: Page, solo: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(`/choreographers.html?test&solo=${solo}`);
  await page.waitForFunction(() => window.__choreo !== undefined);
  await page.evaluate(() => window.__choreo!.ready);
  return errors;
}

async function step(page: Page, n: number): Promise<void> {
  await page.evaluate((frames) => window.__choreo!.step(frames), n);
}

/** Each choreographer alone, and the full graph, at a fixed simulated time (frames at 60 Hz). */
const SHOTS: readonly [string, number][] = [
  ['locomotion', 150], ['gesture', 90], ['gaze', 120], ['reach', 90],
  ['sit', 200], ['ragdoll', 75], ['jump', 100], ['full', 180], ['three', 120],
];

test.describe('choreographers page', () => {
  for (const [solo, frames] of SHOTS) {
    test(`${solo} at frame ${frames}`, async ({ page }) => {
      const errors = await open(page, solo);
      await step(page, frames);
      expect(errors).toEqual([]);
      await expect(page.locator('#viewer')).toHaveScreenshot(`${solo}-${frames}.png`);
    });
  }

  test('the buttons drive the capabilities: sit, then stand', async ({ page }) => {
    const errors = await open(page, 'full');
    await step(page, 60);
    await page.getByRole('button', { name: 'Sit' }).click();
    await step(page, 200);
    expect((await page.evaluate(() => window.__choreo!.statuses())).sit).toMatch(/sitting|done/);
    await page.getByRole('button', { name: 'Stand' }).click();
    await step(page, 240);
    expect((await page.evaluate(() => window.__choreo!.statuses())).sit).toMatch(/standing|done/);
    await page.getByRole('button', { name: 'Push' }).click();
    await step(page, 10);
    expect((await page.evaluate(() => window.__choreo!.statuses())).ragdoll).toMatch(/reacting|recovering/);
    expect(errors).toEqual([]);
  });
});
