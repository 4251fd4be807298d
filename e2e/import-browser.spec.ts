import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { importFile } from '../src/assets/index.ts';
import type { ImportSummary } from '../src/runtime/demo/test-hook.ts';

/**
 * Import runs in the browser with the same code as in Node (issue 3): the page imports
 * real fixture files through `window.__adapt.importBytes`, and this spec imports the same
 * bytes in Node with the same `importFile`; the two must agree.
 */

/** The shared real-world fixtures (read-only, outside the project). */
const FIXTURE_DIR = resolve(process.cwd(), '../shared/fixtures');
const HAS_FIXTURES = existsSync(FIXTURE_DIR);

/** The files compared, by their path inside the fixture folder. */
const FILES = ['characters/RobotExpressive.glb', 'motion/pirouette.bvh'] as const;

/** The Node side: the same fields the page's hook reports, computed here from importFile. */
async function importInNode(bytes: Uint8Array, fileName: string): Promise<ImportSummary> {
  const r = await importFile(bytes, fileName);
  if (!r.ok) return { ok: false, joints: 0, heightM: NaN, clips: [], mapped: 0 };
  return {
    ok: true,
    joints: r.skeleton.jointNames.length,
    heightM: r.report.heightM,
    clips: r.clips.map((c) => c.name),
    mapped: Object.keys(r.mapping.bones).length,
  };
}

/** Opens the demo with the test hook and waits until it is ready. */
async function openDemo(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/demo.html?test');
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt!.ready);
  return errors;
}

test.describe('import in the browser', () => {
  test.skip(!HAS_FIXTURES, `${FIXTURE_DIR} is absent: the browser import check needs the shared fixtures`);

  for (const path of FILES) {
    test(`${path} imports in Chromium as it does in Node`, async ({ page }) => {
      const bytes = new Uint8Array(readFileSync(resolve(FIXTURE_DIR, path)));
      const fileName = path.split('/').pop() as string;
      const node = await importInNode(bytes, fileName);
      expect(node.ok).toBe(true);

      const errors = await openDemo(page);
      const base64 = Buffer.from(bytes).toString('base64');
      const browser = await page.evaluate(([b64, name]) => window.__adapt!.importBytes!(b64, name) as Promise<ImportSummary>, [base64, fileName] as const);

      expect(browser.ok).toBe(true);
      expect(browser.joints).toBe(node.joints);
      expect(Math.abs(browser.heightM - node.heightM)).toBeLessThanOrEqual(1e-6);
      expect(browser.clips).toEqual(node.clips);
      expect(browser.mapped).toBe(node.mapped);
      expect(node.joints).toBeGreaterThan(0);
      expect(node.mapped).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    });
  }
});
