import { spawnSync } from 'node:child_process';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildInspectReport, importGltf } from '../../../src/assets/import/index.ts';
import { FIXTURE_DIR, HAS_FIXTURES } from './fixtures.ts';
import { humanoidSpec, toGlb } from './gltf-builder.ts';

function inspect(...args: string[]): { status: number | null; stdout: string; stderr: string } {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'scripts/inspect.ts', ...args], { cwd: process.cwd(), encoding: 'utf8' });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('the inspect report', () => {
  it('lists joints, mapping, unmapped, height and clips', async () => {
    const r = await importGltf(toGlb(humanoidSpec().spec));
    if (!r.ok) throw new Error('import failed');
    const report = buildInspectReport(r);
    expect(report.joints).toBe(32);
    expect(report.humanoid.hips).toBe('hips');
    expect(report.unmapped).toEqual([]);
    expect(report.heightM).toBeGreaterThan(1.7);
    expect(report.clips).toEqual([]);
  });

  it.skipIf(!HAS_FIXTURES)('npm run inspect -- <file> --json prints one JSON object', () => {
    const out = inspect(resolve(FIXTURE_DIR, 'characters/RobotExpressive.glb'), '--json');
    expect(out.status).toBe(0);
    const lines = out.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const report = JSON.parse(lines[0]);
    expect(report.joints).toBe(43);
    expect(report.humanoid.hips).toBe('Body');
    expect(report.unmapped).toContain('PoleTarget.L');
    expect(report.heightM).toBeGreaterThanOrEqual(1.5);
    expect(report.clips).toHaveLength(14);
    expect(report.clips.find((c: { name: string }) => c.name === 'Walking').durationS).toBeCloseTo(0.958, 3);
  });

  it.skipIf(!HAS_FIXTURES)('--clip keeps one clip, the text form names the mapping, .bvh goes to the BVH importer', () => {
    const one = JSON.parse(inspect(resolve(FIXTURE_DIR, 'characters/Fox.glb'), '--clip', 'Run', '--json').stdout);
    expect(one.clips.map((c: { name: string }) => c.name)).toEqual(['Run']);
    expect(one.lacks).toEqual(['not a humanoid']);
    const text = inspect(resolve(FIXTURE_DIR, 'characters/CesiumMan.glb'));
    expect(text.status).toBe(0);
    expect(text.stdout).toContain('-> hips (topology)');
    expect(text.stdout).toContain('standing height');
    const bvh = JSON.parse(inspect(resolve(FIXTURE_DIR, 'motion/pirouette.bvh'), '--json').stdout);
    expect(bvh.humanoid.hips).toBe('hip');
    expect(bvh.clips[0].frames).toBe(592);
  });

  it('refuses what it cannot read, with a reason', () => {
    const out = inspect('package.json');
    expect(out.status).toBe(1);
    expect(out.stderr).toContain('Unsupported file type');
  });
});
