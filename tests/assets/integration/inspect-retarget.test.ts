import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { summarizeRetarget, traceClip } from '../../../src/assets/merge/index.ts';
import { makeMixamoFbx } from '../fbx/fbx-fixture.ts';
import { FIXTURE_DIR, HAS_FIXTURES, loadFixture } from './fixture-files.ts';

function inspect(...args: string[]): { status: number | null; stdout: string; stderr: string } {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'scripts/inspect.ts', ...args], { cwd: process.cwd(), encoding: 'utf8' });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

const builtinHead = traceClip(createBuiltinSkeleton(), { name: 'rest', fps: 30, nFrames: 1, joints: [], r: new Float32Array(0), loop: false }).rest.headY;

describe('npm run inspect -- <file> --retarget builtin', () => {
  it.skipIf(!HAS_FIXTURES)('reports the retargeted clip\'s head, lowest-foot and hips heights as the issue\'s JSON gives them', async () => {
    const out = inspect(path.resolve(FIXTURE_DIR, 'characters/RobotExpressive.glb'), '--retarget', 'builtin', '--clip', 'Walking', '--json');
    expect(out.status, out.stderr).toBe(0);
    const lines = out.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const report = JSON.parse(lines[0]);
    expect(report.joints).toBe(43);
    expect(report.clips.map((c: { name: string }) => c.name)).toEqual(['Walking']);
    expect(Object.keys(report.retarget)).toEqual(['clip', 'headHeightM', 'footHeightM', 'hipsHeightM']);
    expect(report.retarget.clip).toBe('Walking');
    for (const key of ['headHeightM', 'footHeightM', 'hipsHeightM']) {
      const [lo, hi] = report.retarget[key];
      expect(lo).toBeLessThanOrEqual(hi);
    }
    // the built-in humanoid's size, standing on the floor
    expect(report.retarget.headHeightM[0]).toBeGreaterThan(0.9 * builtinHead);
    expect(report.retarget.headHeightM[1]).toBeLessThan(1.05 * builtinHead);
    expect(report.retarget.footHeightM[0]).toBeGreaterThan(-0.03);
    expect(report.retarget.footHeightM[0]).toBeLessThan(0.03);
    expect(report.retarget.hipsHeightM[0]).toBeGreaterThan(0.7);
    // the same numbers as the library gives
    const r = summarizeRetarget(await loadFixture('characters/RobotExpressive.glb'), { clip: 'Walking' });
    if (!r.ok) throw new Error('summary failed');
    expect(report.retarget).toEqual(JSON.parse(JSON.stringify(r.summary)));
  });

  it.skipIf(!HAS_FIXTURES)('works for .bvh and .vrma (the first clip) and in the text form', () => {
    const bvh = JSON.parse(inspect(path.resolve(FIXTURE_DIR, 'motion/pirouette.bvh'), '--retarget', 'builtin', '--json').stdout);
    expect(bvh.retarget.clip).toBe('pirouette');
    expect(bvh.retarget.hipsHeightM[0]).toBeGreaterThan(0.5);
    const text = inspect(path.resolve(FIXTURE_DIR, 'motion/idle_loop.vrma'), '--retarget', 'builtin');
    expect(text.status).toBe(0);
    expect(text.stdout).toMatch(/retargeted onto the built-in humanoid: idle_loop, sampled at 30 Hz\n {2}head 1\.\d{3} \.\. 1\.\d{3} m, lowest foot -?0\.0\d\d \.\. -?0\.0\d\d m, hips 0\.9\d\d \.\. 0\.9\d\d m/);
  });

  it('works for .fbx (a generated Mixamo-style file)', () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'adapt-inspect-'));
    try {
      const file = path.join(dir, 'Walking.fbx');
      writeFileSync(file, makeMixamoFbx().bytes);
      const out = inspect(file, '--retarget', 'builtin', '--json');
      expect(out.status, out.stderr).toBe(0);
      const report = JSON.parse(out.stdout);
      expect(report.humanoid.hips).toBe('mixamorigHips');
      expect(report.heightM).toBeGreaterThanOrEqual(1.5);
      expect(report.heightM).toBeLessThanOrEqual(2.0);
      expect(report.clips).toEqual([expect.objectContaining({ name: 'Walking', durationS: 1 })]);
      expect(report.retarget.clip).toBe('Walking');
      expect(report.retarget.footHeightM[0]).toBeGreaterThan(-0.03);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it.skipIf(!HAS_FIXTURES)('fails with the reason for a skeleton that is no humanoid, or a clip that is not there', () => {
    const fox = inspect(path.resolve(FIXTURE_DIR, 'characters/Fox.glb'), '--retarget', 'builtin', '--json');
    expect(fox.status).toBe(1);
    expect(fox.stderr).toContain('retarget/missing-hips');
    const none = inspect(path.resolve(FIXTURE_DIR, 'characters/sphere.vrm'), '--retarget', 'builtin');
    expect(none.status).toBe(1);
    expect(none.stderr).toContain('merge/unknown-clip');
  });
});
