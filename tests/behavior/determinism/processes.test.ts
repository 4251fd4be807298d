/**
 * Determinism across processes (DESIGN.md section 8, issue 6): scripts/behavior-log.ts runs
 * the Figure 7 conversation between two wandering real characters, with a ball thrown at
 * one of them, in a fresh Node process. Two runs with seed 7 print identical output (the
 * scheduler log, the task logs, the ball's hit and the world's pose hash); a run with seed 8
 * prints a different log. The runs are separate processes, so no module state is shared.
 */
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const ROOT = fileURLToPath(new URL('../../../', import.meta.url));

interface Output {
  seed: number; frames: number; poseHash: number;
  log: { kind?: string; event?: string; status?: string }[];
  balls: { hits: { actor: string }[] };
  diagnostics: unknown[];
}

function run(seed: number): { text: string; out: Output } {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'scripts/behavior-log.ts', '--seed', String(seed), '--frames', '1200'],
    { cwd: ROOT, encoding: 'utf8', timeout: 20_000, maxBuffer: 64 * 1024 * 1024 });
  if (r.status !== 0) throw new Error(`behavior-log exited ${String(r.status)} ${String(r.signal)}: ${r.stderr}`);
  return { text: r.stdout, out: JSON.parse(r.stdout) as Output };
}

const events = (o: Output): string[] => o.log.filter((e) => e.kind === 'event').map((e) => `${String(e.event)}:${String(e.status)}`);

describe('behavior determinism across Node processes', () => {
  it('the same seed prints the same log and pose hash; another seed prints another log', () => {
    const a = run(7), b = run(7), c = run(8);
    expect(a.out.seed).toBe(7);
    expect(a.out.diagnostics).toEqual([]);
    // The scene did what it says: the conversation ran to success, the ball hit, a flinch followed.
    expect(events(a.out)).toContain('talk#1:success');
    expect(a.out.balls.hits.map((h) => h.actor)).toEqual(['ann']);
    expect(events(a.out).some((e) => e.startsWith('flinch') && e.endsWith(':success'))).toBe(true);
    expect(b.text).toBe(a.text);
    expect(b.out.poseHash).toBe(a.out.poseHash);
    expect(JSON.stringify(c.out.log)).not.toBe(JSON.stringify(a.out.log));
    expect(c.out.poseHash).not.toBe(a.out.poseHash);
  }, 30_000);

  it('refuses a missing seed with exit code 2', () => {
    const r = spawnSync(process.execPath, ['--import', 'tsx', 'scripts/behavior-log.ts'], { cwd: ROOT, encoding: 'utf8', timeout: 20_000 });
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('usage');
  }, 30_000);
});
