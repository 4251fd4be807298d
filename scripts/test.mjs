// `npm test`: typecheck, lint, unit tests, browser tests, in that order. Stops at the first
// failing step with its exit code; prints one summary line per step with the seconds taken.
import { spawnSync } from 'node:child_process';

const steps = [
  { name: 'typecheck', cmd: 'npx', args: ['tsc', '--noEmit', '-p', 'tsconfig.json'] },
  { name: 'lint', cmd: 'npx', args: ['eslint', '--max-warnings', '0', '.'] },
  { name: 'unit', cmd: 'npx', args: ['vitest', 'run'] },
  { name: 'e2e', cmd: 'node', args: ['scripts/e2e.mjs'] },
];

const summary = [];
for (const step of steps) {
  const start = performance.now();
  const result = spawnSync(step.cmd, step.args, { stdio: 'inherit' });
  const seconds = ((performance.now() - start) / 1000).toFixed(1);
  const code = result.error ? 1 : (result.status ?? 1);
  const line = `adapt-web: ${step.name.padEnd(9)} ${code === 0 ? 'ok' : `FAILED (exit ${code})`} in ${seconds} s`;
  summary.push(line);
  console.log(line);
  if (code !== 0) {
    if (result.error) console.error(`adapt-web: could not run ${step.cmd}: ${result.error.message}`);
    console.log(summary.join('\n'));
    process.exit(code);
  }
}
console.log(summary.join('\n'));
