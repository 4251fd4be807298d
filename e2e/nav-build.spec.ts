import { expect, test } from '@playwright/test';

test.describe('navmesh worker page', () => {
  test('builds a tiled navmesh in a real module worker and shows its progress', async ({ page }) => {
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto('/nav.html');
    const status = page.locator('#nav-status');
    await expect(status).toHaveAttribute('data-state', /done|failed|error/, { timeout: 45_000 });
    expect(await status.getAttribute('data-state')).toBe('done');
    const result = await page.evaluate(() => window.__navResult!);
    const progress = await page.evaluate(() => window.__navProgress!);
    expect(result.ok).toBe(true);
    expect(result.polys).toBeGreaterThan(0);
    expect(result.tiles).toBeGreaterThan(1);
    expect(result.storedBytes).toBeGreaterThan(0);
    expect(new Set(progress).size).toBeGreaterThanOrEqual(2);
    expect(progress.filter((t) => /^building navmesh: tile \d+ of \d+$/.test(t)).length).toBeGreaterThanOrEqual(2);
    await expect(page.locator('#nav-result')).toContainText(`${result.polys} polygons`);
    expect(errors).toEqual([]);
  });
});
