import { readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { importFbx } from '../../../src/assets/fbx/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { CORE_BONES, type ImportResult, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { traceClip } from '../../../src/assets/merge/index.ts';
import { retargetClip } from '../../../src/assets/retarget/index.ts';
import { bindClip, clipDuration, sampleClip } from '../../../src/core/clip/index.ts';
import { DIAGNOSTIC_CATALOGUE, type Diagnostic, type DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { createPose } from '../../../src/core/pose/index.ts';
import { computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { makeMixamoFbx, MIXAMO_BOB_CM, MIXAMO_SWING_DEG, type MixamoFbxOptions } from './fbx-fixture.ts';

async function load(options: MixamoFbxOptions = {}, fileName = 'Walking.fbx'): Promise<ImportSuccess> {
  const r = await importFbx(makeMixamoFbx(options).bytes, { fileName });
  if (!r.ok) throw new Error(r.diagnostics.map((d) => `${d.code}: ${d.message}`).join('; '));
  return r;
}

/** Asserts a refusal with exactly this error code, nothing half-imported, and words in the message. */
function expectRefused(r: ImportResult, code: DiagnosticCode, ...words: string[]): Diagnostic {
  expect(r.ok).toBe(false);
  expect(Object.keys(r).sort()).toEqual(['diagnostics', 'ok']);
  const d = r.diagnostics.find((e) => e.severity === 'error' && e.code === code);
  expect(d, JSON.stringify(r.diagnostics)).toBeDefined();
  for (const w of words) expect(d?.message).toContain(w);
  return d as Diagnostic;
}

describe('FBX import (through three.js FBXLoader, in Node without a DOM)', () => {
  it.each([['mixamorig:', 'mixamorigHips'], ['mixamorig', 'mixamorigHips'], ['', 'Hips']])('maps a Mixamo rig named with prefix "%s"', async (prefix, hips) => {
    const r = await load({ prefix });
    expect(r.report.format).toBe('fbx');
    expect(r.mapping.missing).toEqual([]);
    for (const bone of CORE_BONES) expect(r.mapping.method[bone], bone).toBe('name');
    expect(r.mapping.bones.hips).toBe(hips);
    expect(r.mapping.bones.leftUpperArm).toBe(`${prefix.replace(':', '')}LeftArm`);
    expect(r.mapping.bones.leftToes).toBe(`${prefix.replace(':', '')}LeftToeBase`);
    expect(r.mapping.bones.upperChest).toBe(`${prefix.replace(':', '')}Spine2`);
  });

  it('applies the file\'s unit: a character in centimetres stands at its own height, 1.5 to 2.0 m', async () => {
    const cm = await load();
    expect(cm.report.heightM).toBeGreaterThanOrEqual(1.5);
    expect(cm.report.heightM).toBeLessThanOrEqual(2.0);
    expect(cm.report.heightM).toBeCloseTo(1.765, 2);
    expect(cm.report.rescaled).toBe(false);
    expect(cm.diagnostics.find((d) => d.code === 'fbx/units')?.message).toContain('centimetres');
    // Blender's export: metres as the file unit, an armature scaled 0.01 over bones in centimetres
    const blender = await load({ unitScaleFactor: 100, armatureScale: 0.01 });
    expect(Math.abs(blender.report.heightM - cm.report.heightM)).toBeLessThan(1e-3);
    expect(blender.report.rescaled).toBe(false);
    // no UnitScaleFactor: FBX's default, centimetres
    expect((await load({ unitScaleFactor: null })).report.heightM).toBeCloseTo(cm.report.heightM, 6);
    // an implausible height (centimetre values in a file that says metres) is rescaled to 1.75 m, and says so
    const huge = await load({ unitScaleFactor: 100 });
    expect(huge.report.rescaled).toBe(true);
    expect(huge.report.heightM).toBeCloseTo(1.75, 6);
    expect(huge.diagnostics.map((d) => d.code)).toContain('import/rescaled');
  });

  it('stands upright facing +Z on the floor', async () => {
    const r = await load();
    const s = r.skeleton, n = s.parents.length, t = new Float32Array(3 * n), q = new Float32Array(4 * n);
    computeWorldTransforms(s, s.restT, s.restR, t, q);
    const y = (b: keyof typeof s.humanoid): number => t[3 * (s.humanoid[b] as number) + 1];
    expect(y('head')).toBeGreaterThan(y('hips'));
    // the importer puts the floor under its sole estimate (a little below the toe joints): everything rises by that
    const lift = r.report.correction.offset[1];
    expect(Math.abs(lift)).toBeLessThan(0.03);
    expect(Math.abs(y('hips') - (0.96 + lift))).toBeLessThan(1e-3);
    expect(t[3 * (s.humanoid.leftUpperArm as number)]).toBeGreaterThan(0);
    expect(t[3 * (s.humanoid.leftToes as number) + 2]).toBeGreaterThan(t[3 * (s.humanoid.leftFoot as number) + 2]);
    expect(r.report.restPose).toBe('T-pose');
  });

  it('keeps the clip: named after the file, 1 s at 30 Hz, the hips bob and the thigh swing as authored', async () => {
    const r = await load();
    expect(r.clips).toHaveLength(1);
    const clip = r.clips[0];
    expect(clip.name).toBe('Walking');
    expect(clip.fps).toBe(30);
    expect(clip.nFrames).toBe(31);
    expect(clipDuration(clip)).toBeCloseTo(1, 6);
    expect(bindClip(clip, r.skeleton).missing).toEqual([]);
    const trace = traceClip(r.skeleton, clip);
    const bob = Math.max(...trace.hipsY) - Math.min(...trace.hipsY);
    expect(Math.abs(bob - MIXAMO_BOB_CM / 100)).toBeLessThan(1e-3);
    // the left thigh at a quarter cycle: turned by the swing amplitude from rest
    const s = r.skeleton, n = s.parents.length, pose = createPose(s);
    pose.t.set(s.restT); pose.r.set(s.restR);
    sampleClip(bindClip(clip, s), { time: 0.25 }, pose);
    const t = new Float32Array(3 * n), anim = new Float32Array(4 * n), restR = new Float32Array(4 * n);
    computeWorldTransforms(s, pose.t, pose.r, t, anim);
    computeWorldTransforms(s, s.restT, s.restR, t, restR);
    const thigh = s.humanoid.leftUpperLeg as number, hips = s.humanoid.hips as number;
    const relative = (w: Float32Array): Float32Array => {
      // the thigh relative to the hips (the hips turn too)
      const h = [-w[4 * hips], -w[4 * hips + 1], -w[4 * hips + 2], w[4 * hips + 3]], b = Array.from(w.subarray(4 * thigh, 4 * thigh + 4));
      return Float32Array.of(
        h[3] * b[0] + h[0] * b[3] + h[1] * b[2] - h[2] * b[1], h[3] * b[1] - h[0] * b[2] + h[1] * b[3] + h[2] * b[0],
        h[3] * b[2] + h[0] * b[1] - h[1] * b[0] + h[2] * b[3], h[3] * b[3] - h[0] * b[0] - h[1] * b[1] - h[2] * b[2]);
    };
    expect(Math.abs(quatAngleDeg(relative(anim), 0, relative(restR), 0) - MIXAMO_SWING_DEG)).toBeLessThan(0.5);
  });

  it('plays retargeted onto the built-in humanoid without NaN, feet on the floor', async () => {
    const r = await load();
    const rt = retargetClip(r.clips[0], r.skeleton, createBuiltinSkeleton());
    if (!rt.ok) throw new Error('retarget failed');
    const t = traceClip(createBuiltinSkeleton(), rt.clip);
    expect(t.finite).toBe(true);
    expect(Math.min(...t.lowestSole)).toBeGreaterThan(-0.03);
    expect(Math.min(...t.lowestSole)).toBeLessThan(0.03);
  });

  it('reads an animation-only download (bones, no skinned mesh), and a file with an embedded texture', async () => {
    const bare = await load({ skin: false });
    expect(bare.mapping.missing).toEqual([]);
    expect(bare.clips).toHaveLength(1);
    const textured = await load({ texture: true });
    expect(textured.diagnostics.map((d) => d.code)).toContain('fbx/textures-skipped');
    expect(textured.skeleton.jointNames).toEqual((await load()).skeleton.jointNames);
  });

  it('refuses a broken FBX with a diagnostic that names the problem, and nothing half-imported', async () => {
    const { bytes } = makeMixamoFbx();
    for (const frac of [0.2, 0.6, 0.99]) expectRefused(await importFbx(bytes.subarray(0, Math.floor(bytes.length * frac)), { fileName: 'cut.fbx' }), 'fbx/truncated', '"cut.fbx"', 'cut short');
    expectRefused(await importFbx(new TextEncoder().encode('solid cube\nfacet normal 0 0 1\n'), { fileName: 'cube.fbx' }), 'fbx/unreadable', '"cube.fbx"', 'could not be read by FBXLoader');
    const mesh = '; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 7400\n}\nObjects:  {\n\tModel: 1, "Model::Empty", "Null" {\n\t}\n}\nConnections:  {\n\tC: "OO",1,0\n}\n';
    expectRefused(await importFbx(new TextEncoder().encode(mesh), { fileName: 'box.fbx' }), 'fbx/no-bones', '"box.fbx"', 'no bones');
    expectRefused(await importFbx(bytes, { fileName: 'big.fbx', maxBytes: 1024 }), 'import/too-large', '"big.fbx"', `${bytes.length} bytes`, '1.0 KiB');
  });

  it('reads the binary format, as Mixamo downloads come: the same skeleton and clip as the ASCII file', async () => {
    const ascii = await load(), binary = await load({ format: 'binary' });
    expect(binary.report.format).toBe('fbx');
    expect(binary.skeleton.jointNames).toEqual(ascii.skeleton.jointNames);
    expect(binary.report.heightM).toBeCloseTo(ascii.report.heightM, 6);
    let worst = 0;
    for (let i = 0; i < ascii.skeleton.restT.length; i++) worst = Math.max(worst, Math.abs(ascii.skeleton.restT[i] - binary.skeleton.restT[i]));
    for (let i = 0; i < ascii.clips[0].r.length; i++) worst = Math.max(worst, Math.abs(ascii.clips[0].r[i] - binary.clips[0].r[i]));
    expect(worst).toBeLessThan(1e-6);
    // an embedded image in a binary file goes through a blob URL: still no DOM needed
    const textured = await load({ format: 'binary', texture: true });
    expect(textured.diagnostics.map((d) => d.code)).toContain('fbx/textures-skipped');
  });

  it('refuses a binary FBX cut short', async () => {
    const { bytes } = makeMixamoFbx({ format: 'binary' });
    for (const frac of [0.05, 0.5, 0.95]) expectRefused(await importFbx(bytes.subarray(0, Math.floor(bytes.length * frac)), { fileName: 'cut.fbx' }), 'fbx/truncated', '"cut.fbx"', 'cut short');
    const head = new Uint8Array(27 + 13 + 8);
    head.set(new TextEncoder().encode('Kaydara FBX Binary  \0\x1a\0'), 0);
    new DataView(head.buffer).setUint32(23, 7400, true);
    // a top-level record "Objects" claiming to end at byte 5000
    new DataView(head.buffer).setUint32(27, 5000, true);
    head[27 + 12] = 7;
    head.set(new TextEncoder().encode('Objects'), 27 + 13);
    expectRefused(await importFbx(head, { fileName: 'cut.fbx' }), 'fbx/truncated', '"Objects"', '5000');
    expectRefused(await importFbx(head.subarray(0, 20)), 'fbx/truncated', 'header');
  });

  it('gives every fbx/ code of the catalogue in some case', async () => {
    const seen = new Set<string>();
    const { bytes } = makeMixamoFbx({ texture: true });
    for (const r of [await importFbx(bytes), await importFbx(bytes.subarray(0, 100)), await importFbx(new TextEncoder().encode('{}')),
      await importFbx(new TextEncoder().encode('; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 7400\n}\nObjects:  {\n\tModel: 1, "Model::Empty", "Null" {\n\t}\n}\nConnections:  {\n\tC: "OO",1,0\n}\n'))]) {
      for (const d of r.diagnostics) seen.add(d.code);
    }
    const catalogue = Object.keys(DIAGNOSTIC_CATALOGUE).filter((c) => c.startsWith('fbx/')).sort();
    expect([...seen].filter((c) => c.startsWith('fbx/')).sort()).toEqual(catalogue);
  });
});

/** Every .ts file under `dir`. */
function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = path.join(dir, f);
    return statSync(p).isDirectory() ? sources(p) : p.endsWith('.ts') ? [p] : [];
  });
}

describe('three.js in src/assets', () => {
  it('is imported by the FBX adapter only', () => {
    const users = sources(path.resolve(process.cwd(), 'src/assets')).filter((f) => /from ['"]three(\/[^'"]*)?['"]/.test(readFileSync(f, 'utf8')));
    expect(users.map((f) => path.relative(process.cwd(), f))).toEqual([path.join('src', 'assets', 'fbx', 'fbx-loader-adapter.ts')]);
  });
});
