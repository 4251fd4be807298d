// `npm test`: typecheck, lint, unit tests, browser tests, in that order. Stops at the first
// failing step with its exit code; prints one summary line per step with the seconds taken,
// and last the plain count of tests: "adapt-web: N passed, M failed".
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';

const resultsDir = '.test-counts'; // not test-results/: Playwright empties that folder
rmSync(resultsDir, { recursive: true, force: true });
mkdirSync(resultsDir, { recursive: true });
const vitestJson = `${resultsDir}/vitest.json`;
const playwrightJson = `${resultsDir}/playwright.json`;

const steps = [
  { name: 'typecheck', cmd: 'npx', args: ['tsc', '--noEmit', '-p', 'tsconfig.json'] },
  { name: 'lint', cmd: 'npx', args: ['eslint', '--max-warnings', '0', '.'] },
  { name: 'unit', cmd: 'npx', args: ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${vitestJson}`] },
  { name: 'e2e', cmd: 'node', args: ['scripts/e2e.mjs', '--reporter=line,json'], env: { PLAYWRIGHT_JSON_OUTPUT_NAME: playwrightJson } },
];

/** Passed and failed counts from the runners' JSON reports (missing reports count nothing). */
function counts() {
  let passed = 0, failed = 0;
  try {
    const v = JSON.parse(readFileSync(vitestJson, 'utf8'));
    passed += v.numPassedTests ?? 0;
    failed += v.numFailedTests ?? 0;
  } catch { /* the unit step did not run */ }
  try {
    const p = JSON.parse(readFileSync(playwrightJson, 'utf8'));
    passed += (p.stats?.expected ?? 0) + (p.stats?.flaky ?? 0);
    failed += p.stats?.unexpected ?? 0;
  } catch { /* the e2e step did not run */ }
  return { passed, failed };
}

const summary = [];
function finish(code) {
  console.log(summary.join('\n'));
  const { passed, failed } = counts();
  console.log(`adapt-web: ${passed} passed, ${failed} failed`);
  process.exit(code);
}

for (const step of steps) {
  const start = performance.now();
  const result = spawnSync(step.cmd, step.args, { stdio: 'inherit', env: { ...process.env, ...step.env } });
  const seconds = ((performance.now() - start) / 1000).toFixed(1);
  const code = result.error ? 1 : (result.status ?? 1);
  const line = `adapt-web: ${step.name.padEnd(9)} ${code === 0 ? 'ok' : `FAILED (exit ${code})`} in ${seconds} s`;
  summary.push(line);
  console.log(line);
  if (code !== 0) {
    if (result.error) console.error(`adapt-web: could not run ${step.cmd}: ${result.error.message}`);
    finish(code);
  }
}
finish(0);
