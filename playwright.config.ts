import { defineConfig } from '@playwright/test';

/**
 * Browser tests (e2e/). Run through `npm run test:e2e` (scripts/e2e.mjs), which finds Chromium
 * and sets CHROMIUM_PATH. Rendering is SwiftShader, so the viewport is small and the specs
 * render fixed simulated times through the page's `?test` hook (DESIGN.md section 9).
 */
const isCI = Boolean(process.env.CI);

export default defineConfig({
  testDir: 'e2e',
  workers: 1,
  retries: 0,
  forbidOnly: isCI,
  timeout: 60_000,
  reporter: isCI ? 'line' : 'list',
  expect: {
    timeout: 15_000,
    toHaveScreenshot: { threshold: 0, maxDiffPixels: 0, animations: 'disabled' },
  },
  webServer: [
    {
      command: 'npx vite build && npx vite preview --port 4173 --strictPort',
      url: 'http://localhost:4173',
      reuseExistingServer: !isCI,
      timeout: 120_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
    {
      // The embedding examples (e2e/embed.spec.ts): the built library and React page, served
      // from the project root with the cross-origin-isolation headers.
      command: 'npm run -s build:lib && npm run -s build:examples && node scripts/serve-static.mjs 4174',
      url: 'http://localhost:4174/examples/embed/plain.html',
      reuseExistingServer: !isCI,
      timeout: 180_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
  ],
  use: {
    baseURL: 'http://localhost:4173',
    browserName: 'chromium',
    viewport: { width: 720, height: 400 },
    deviceScaleFactor: 1,
    launchOptions: {
      executablePath: process.env.CHROMIUM_PATH,
      // TOOLCHAIN.md: exactly these; never --user-data-dir (Playwright makes a fresh profile).
      args: [
        '--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic',
        '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
      ],
    },
  },
});
