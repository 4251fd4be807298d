import { describe, expect, it } from 'vitest';
import { importFile } from '../../../src/assets/index.ts';
import { importGltf, standingHeight, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { HAS_FIXTURES, readFixture } from './fixtures.ts';

function ok(r: Awaited<ReturnType<typeof importGltf>>): ImportSuccess {
  if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join('; '));
  return r;
}

/** The head joint's rest height, metres. */
function restHeadY(s: SkeletonDef): number {
  const n = s.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  return t[3 * (s.humanoid.head as number) + 1];
}

describe.skipIf(!HAS_FIXTURES)('heightM on a real character (RobotExpressive.glb)', () => {
  const fileName = 'RobotExpressive.glb';

  it('heightM 1.6 makes it stand 1.6 m, every joint scaled alike', async () => {
    const bytes = readFixture(`characters/${fileName}`);
    const plain = ok(await importGltf(bytes, { fileName }));
    const tall = ok(await importGltf(bytes, { fileName, heightM: 1.6 }));
    expect(Math.abs(tall.report.heightM - 1.6)).toBeLessThan(1e-6);
    // measured again from the skeletons as imported (joints only, so no mesh head top): in proportion
    const measured = standingHeight(tall.skeleton, tall.mapping) / standingHeight(plain.skeleton, plain.mapping);
    expect(Math.abs(measured - 1.6 / plain.report.heightM)).toBeLessThan(1e-5);
    expect(tall.skeleton.jointNames).toEqual(plain.skeleton.jointNames);
    const ratio = restHeadY(tall.skeleton) / restHeadY(plain.skeleton);
    expect(Math.abs(ratio - 1.6 / plain.report.heightM)).toBeLessThan(1e-5);
  });

  it('importFile passes heightM on', async () => {
    const r = ok(await importFile(readFixture(`characters/${fileName}`), fileName, { heightM: 1.6 }));
    expect(Math.abs(r.report.heightM - 1.6)).toBeLessThan(1e-6);
  });
});
