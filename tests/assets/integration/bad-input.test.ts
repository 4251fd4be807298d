import { readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import type { ImportResult } from '../../../src/assets/import/index.ts';
import { importFile } from '../../../src/assets/merge/index.ts';
import type { DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { chainBvh } from '../bvh/bvh-texts.ts';
import { makeMixamoFbx } from '../fbx/fbx-fixture.ts';
import { humanoidSpec, toGlb, toGltfJson } from '../import/gltf-builder.ts';
import { FIXTURE_DIR, HAS_FIXTURES } from './fixture-files.ts';

/** A refusal with this error code, only `ok` and `diagnostics` (nothing half-imported), and the words in its message. */
function expectRefused(r: ImportResult, code: DiagnosticCode, ...words: string[]): void {
  expect(r.ok).toBe(false);
  expect(Object.keys(r).sort()).toEqual(['diagnostics', 'ok']);
  const errors = r.diagnostics.filter((d) => d.severity === 'error');
  expect(errors.map((d) => d.code), JSON.stringify(r.diagnostics)).toContain(code);
  const d = errors.find((e) => e.code === code);
  for (const w of words) expect(d?.message).toContain(w);
}

const text = (s: string): Uint8Array => new TextEncoder().encode(s);

/** A VRM 0.x file whose declared map gives the left hand a node that does not exist. */
function brokenVrm(): Uint8Array {
  const { spec, jointNode } = humanoidSpec();
  const humanBones = [{ bone: 'hips', node: jointNode('hips') }, { bone: 'leftHand', node: 999 }];
  return toGlb({ ...spec, extensions: { VRM: { specVersion: '0.0', humanoid: { humanBones } } }, extensionsUsed: ['VRM'] });
}

describe('bad input through importFile, whatever the format', () => {
  it('a truncated GLB', async () => {
    const glb = toGlb(humanoidSpec().spec);
    expectRefused(await importFile(glb.subarray(0, Math.floor(glb.length / 2)), 'robot.glb'), 'import/truncated', 'cut short');
  });

  it.skipIf(!HAS_FIXTURES)('a truncated real GLB and a truncated real BVH', async () => {
    const robot = new Uint8Array(readFileSync(path.resolve(FIXTURE_DIR, 'characters/RobotExpressive.glb')));
    expectRefused(await importFile(robot.subarray(0, 200_000), 'RobotExpressive.glb'), 'import/truncated');
    const bvh = new Uint8Array(readFileSync(path.resolve(FIXTURE_DIR, 'motion/pirouette.bvh')));
    const cut = await importFile(bvh.subarray(0, Math.floor(bvh.length * 0.7)), 'pirouette.bvh');
    expect(cut.ok).toBe(false);
    expect(Object.keys(cut).sort()).toEqual(['diagnostics', 'ok']);
    expect(cut.diagnostics[0].code).toMatch(/^bvh\/(channel-count|frame-count)$/);
  });

  it('a glTF with no skin', async () => {
    expectRefused(await importFile(toGltfJson({ nodes: [{ name: 'box', mesh: true }] }), 'box.gltf'), 'import/no-skin', 'no skin');
  });

  it('a BVH whose channel count does not match its data', async () => {
    const bvh = chainBvh().replace('10 20 30\n', '10 20\n');
    expectRefused(await importFile(text(bvh), 'chain.bvh'), 'bvh/channel-count', 'Frame 0', '8 values', '9 channels');
  });

  it('a file over the size cap says which file, its size and the cap, in every format', async () => {
    const cap = { maxBytes: 1024 };
    const glb = toGlb(humanoidSpec().spec);
    expectRefused(await importFile(glb, 'robot.glb', cap), 'import/too-large', `${glb.length} bytes`, '1.0 KiB');
    expectRefused(await importFile(glb, 'idle.vrma', cap), 'import/too-large', `${glb.length} bytes`);
    const bvh = text(chainBvh().repeat(1).padEnd(2048, ' '));
    expectRefused(await importFile(bvh, 'walk.bvh', cap), 'bvh/too-large', '"walk.bvh"', '2048 bytes', '1024 bytes');
    const fbx = makeMixamoFbx().bytes;
    expectRefused(await importFile(fbx, 'walk.fbx', cap), 'import/too-large', '"walk.fbx"', `${fbx.length} bytes`, '1.0 KiB');
  });

  it('a VRM with a broken bone map', async () => {
    expectRefused(await importFile(brokenVrm(), 'avatar.vrm'), 'import/vrm-unknown-node', 'leftHand', '999');
  });

  it('a broken FBX', async () => {
    const fbx = makeMixamoFbx().bytes;
    expectRefused(await importFile(fbx.subarray(0, Math.floor(fbx.length * 0.8)), 'walk.fbx'), 'fbx/truncated', '"walk.fbx"', 'cut short');
    expectRefused(await importFile(text('not an fbx at all'), 'walk.fbx'), 'fbx/unreadable', '"walk.fbx"');
  });

  it('a file of a type no importer reads', async () => {
    expectRefused(await importFile(text('v 0 0 0'), 'level.obj'), 'merge/unsupported-file', '"level.obj"', '.obj', '.fbx');
    expectRefused(await importFile(text(''), 'README'), 'merge/unsupported-file', 'no extension');
  });
});
