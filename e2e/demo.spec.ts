import { expect, test, type Locator, type Page } from '@playwright/test';

/** 90 fixed frames at 60 Hz: the simulated time the visual checks render. */
const FRAMES = 90;

/** Opens the demo with the test hook and waits until its world is attached and drawn. */
async function openDemo(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/demo.html?test');
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt!.ready);
  expect(errors).toEqual([]);
}

/** Steps the page's world `n` frames and waits for the drawn frame. */
async function step(page: Page, n: number): Promise<void> {
  await page.evaluate((frames) => window.__adapt!.step(frames), n);
}

/** The canvas pixels as PNG bytes (the canvas box holds the whole character). */
async function canvasPixels(page: Page): Promise<Buffer> {
  return page.locator('#viewer').screenshot({ animations: 'disabled' });
}

/**
 * Moves the first parameter slider to the far end from where it stands, as a user would.
 * Returns the label showing that parameter's current value, and the label's text before.
 */
async function moveFirstSlider(page: Page): Promise<{ label: Locator; before: string }> {
  const row = page.locator('#params .param').first();
  const slider = row.locator('input[type="range"]');
  await expect(slider).toBeVisible();
  const { min, max, value } = await slider.evaluate((el: HTMLInputElement) => ({
    min: Number(el.min), max: Number(el.max), value: Number(el.value),
  }));
  const next = value > (min + max) / 2 ? min : max;
  const label = row.locator('.param-value');
  const before = await label.innerText();
  await slider.fill(String(next));
  await expect(slider).toHaveValue(String(next));
  return { label, before };
}

test.describe('demo page', () => {
  test('renders through WebGL2 and runs no loop under ?test', async ({ page }) => {
    await openDemo(page);
    const canvas = page.locator('#viewer');
    await expect(canvas).toHaveAttribute('data-webgl', '2');
    const isWebGL2 = await canvas.evaluate((el: HTMLCanvasElement) => el.getContext('webgl2') instanceof WebGL2RenderingContext);
    expect(isWebGL2).toBe(true);
    await page.waitForTimeout(300);
    expect(await page.evaluate(() => window.__adapt!.frame())).toBe(0);
  });

  test('shows one labelled slider per pose graph parameter', async ({ page }) => {
    await openDemo(page);
    const rows = page.locator('#params .param');
    expect(await rows.count()).toBeGreaterThan(0);
    const first = rows.first();
    await expect(first.locator('.param-name')).not.toHaveText('');
    await expect(first.locator('.param-value')).toHaveText(/^-?\d+\.\d\d$/);
  });

  test('steps fixed frames deterministically, and a slider changes the pose', async ({ page }) => {
    await openDemo(page);
    await step(page, FRAMES);
    const state = await page.evaluate(() => ({ frame: window.__adapt!.frame(), time: window.__adapt!.time(), hash: window.__adapt!.hash() }));
    expect(state.frame).toBe(FRAMES);
    expect(state.time).toBeCloseTo(FRAMES / 60, 9);
    const before = await canvasPixels(page);

    // The same frames from a fresh page give the same pose and the same pixels.
    await openDemo(page);
    await step(page, FRAMES);
    expect(await page.evaluate(() => window.__adapt!.hash())).toBe(state.hash);
    expect((await canvasPixels(page)).equals(before)).toBe(true);

    // Moving a slider before the same frames gives another pose and other pixels.
    await openDemo(page);
    const moved = await moveFirstSlider(page);
    await step(page, FRAMES);
    await expect(moved.label).not.toHaveText(moved.before);
    expect(await page.evaluate(() => window.__adapt!.hash())).not.toBe(state.hash);
    expect((await canvasPixels(page)).equals(before)).toBe(false);
  });

  test('looks the same at 1.5 s of simulated time', async ({ page }) => {
    await openDemo(page);
    await step(page, FRAMES);
    await expect(page.locator('#viewer')).toHaveScreenshot('demo-1.5s.png');
  });
});
