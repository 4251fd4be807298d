/**
 * The baked clips against an independent reference: gltf-transform's own world matrices of
 * the file's nodes, with the channels sampled here (lerp, slerp), then the import's reported
 * correction applied. Joint positions must agree frame by frame.
 */
import { NodeIO, type Node as GltfNode } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { importGltf, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { HAS_FIXTURES, readFixture } from './fixtures.ts';

function sample(times: ArrayLike<number>, values: ArrayLike<number>, size: number, t: number): number[] {
  let i = 0;
  while (i < times.length - 2 && times[i + 1] <= t) i++;
  const u = times.length < 2 ? 0 : Math.min(1, Math.max(0, (t - times[i]) / (times[i + 1] - times[i])));
  const a = Array.from({ length: size }, (_, k) => values[i * size + k]);
  if (times.length < 2 || t <= times[0]) return a;
  const b = Array.from({ length: size }, (_, k) => values[(i + 1) * size + k]);
  if (size === 3) return a.map((v, k) => v + (b[k] - v) * u);
  let d = a.reduce((s, v, k) => s + v * b[k], 0);
  if (d < 0) { for (let k = 0; k < 4; k++) b[k] = -b[k]; d = -d; }
  const th = Math.acos(Math.min(1, d));
  const ka = th < 1e-6 ? 1 - u : Math.sin((1 - u) * th) / Math.sin(th), kb = th < 1e-6 ? u : Math.sin(u * th) / Math.sin(th);
  const q = a.map((v, k) => v * ka + b[k] * kb);
  const l = Math.hypot(...q);
  return q.map((v) => v / l);
}

function applyCorrection(r: ImportSuccess, p: number[]): number[] {
  const { rotation: [qx, qy, qz, qw], scale, offset } = r.report.correction;
  const tx = 2 * (qy * p[2] - qz * p[1]), ty = 2 * (qz * p[0] - qx * p[2]), tz = 2 * (qx * p[1] - qy * p[0]);
  const v = [p[0] + qw * tx + qy * tz - qz * ty, p[1] + qw * ty + qz * tx - qx * tz, p[2] + qw * tz + qx * ty - qy * tx];
  return v.map((c, k) => scale * c + offset[k]);
}

async function compare(path: string, clipName: string | null): Promise<number> {
  const bytes = readFixture(path);
  const r = await importGltf(bytes);
  if (!r.ok) throw new Error('import failed');
  const doc = await new NodeIO().readBinary(bytes);
  const nodes = doc.getRoot().listNodes();
  const anims = doc.getRoot().listAnimations();
  // joints by name among the skin's joints (RobotExpressive reuses joint names for mesh nodes)
  const joints = doc.getRoot().listSkins()[0].listJoints();
  const anim = clipName === null ? anims[0] : anims.find((a) => a.getName() === clipName);
  const clip = clipName === null ? r.clips[0] : r.clips.find((c) => c.name === clipName);
  if (!anim || !clip) throw new Error('no clip');
  const rest = new Map<GltfNode, { t: number[]; r: number[] }>();
  for (const n of nodes) rest.set(n, { t: [...n.getTranslation()], r: [...n.getRotation()] });
  let start = Infinity;
  for (const s of anim.listSamplers()) start = Math.min(start, s.getInput()!.getArray()![0]);
  const s = r.skeleton, nJ = s.parents.length, c = clip.joints.length;
  let worst = 0;
  for (let k = 0; k < clip.nFrames; k += 3) {
    const time = start + k / clip.fps;
    for (const [n, v] of rest) { n.setTranslation(v.t as [number, number, number]); n.setRotation(v.r as [number, number, number, number]); }
    for (const ch of anim.listChannels()) {
      const node = ch.getTargetNode(), path = ch.getTargetPath(), smp = ch.getSampler();
      if (!node || !smp || (path !== 'translation' && path !== 'rotation')) continue;
      const v = sample(smp.getInput()!.getArray()!, smp.getOutput()!.getArray()!, path === 'rotation' ? 4 : 3, time);
      if (path === 'rotation') node.setRotation(v as [number, number, number, number]); else node.setTranslation(v as [number, number, number]);
    }
    const lt = s.restT.slice(), lr = s.restR.slice();
    clip.joints.forEach((name, ci) => {
      const j = s.jointNames.indexOf(name);
      lr.set(clip.r.subarray(4 * (k * c + ci), 4 * (k * c + ci) + 4), 4 * j);
      if (clip.t) lt.set(clip.t.subarray(3 * (k * c + ci), 3 * (k * c + ci) + 3), 3 * j);
    });
    const wt = new Float32Array(3 * nJ), wr = new Float32Array(4 * nJ);
    computeWorldTransforms(s, lt, lr, wt, wr);
    for (let j = 0; j < nJ; j++) {
      const node = joints.find((n) => n.getName() === s.jointNames[j]) as GltfNode;
      const m = node.getWorldMatrix();
      const want = applyCorrection(r, [m[12], m[13], m[14]]);
      for (let a = 0; a < 3; a++) worst = Math.max(worst, Math.abs(want[a] - wt[3 * j + a]));
    }
  }
  return worst;
}

describe.skipIf(!HAS_FIXTURES)('baked clips against gltf-transform world matrices', () => {
  it('CesiumMan walk: every joint within 1 mm in every third frame', async () => {
    expect(await compare('characters/CesiumMan.glb', null)).toBeLessThan(1e-3);
  });
  it('RobotExpressive Walking and Wave (through its armature at scale 100): within 1 mm', async () => {
    expect(await compare('characters/RobotExpressive.glb', 'Walking')).toBeLessThan(1e-3);
    expect(await compare('characters/RobotExpressive.glb', 'Wave')).toBeLessThan(1e-3);
  });
});
