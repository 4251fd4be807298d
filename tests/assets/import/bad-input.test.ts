import { describe, expect, it } from 'vitest';
import { importGltf, importVrma, type ImportResult } from '../../../src/assets/import/index.ts';
import type { DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { HAS_FIXTURES, readFixture } from './fixtures.ts';
import { buildGltf, humanoidSpec, toGlb, toGltfJson, type GltfSpec } from './gltf-builder.ts';

/** Asserts a refusal with exactly this error code and nothing half-imported. */
function expectRefused(r: ImportResult, code: DiagnosticCode, ...words: string[]): void {
  expect(r.ok).toBe(false);
  expect(Object.keys(r).sort()).toEqual(['diagnostics', 'ok']);
  const errors = r.diagnostics.filter((d) => d.severity === 'error');
  expect(errors.map((d) => d.code)).toContain(code);
  const d = errors.find((e) => e.code === code);
  for (const w of words) expect(d?.message).toContain(w);
}

/** A VRM 0.x file: the reference humanoid with a declared map that `edit` may break. */
function vrm0(edit: (bones: { bone: string; node: number }[]) => void): Uint8Array {
  const { spec, jointNode } = humanoidSpec();
  const bones = (['hips', 'spine', 'chest', 'neck', 'head', 'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightUpperArm', 'rightLowerArm', 'rightHand',
    'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot'] as const).map((bone) => ({ bone, node: jointNode(bone) }));
  edit(bones);
  return toGlb({ ...spec, extensions: { VRM: { specVersion: '0.0', humanoid: { humanBones: bones } } }, extensionsUsed: ['VRM'] });
}

describe('bad input', () => {
  it('a truncated GLB says it was cut short', async () => {
    const glb = toGlb(humanoidSpec().spec);
    expectRefused(await importGltf(glb.subarray(0, Math.floor(glb.length * 0.6))), 'import/truncated', 'cut short');
    expectRefused(await importGltf(glb.subarray(0, 16)), 'import/truncated');
  });

  it.skipIf(!HAS_FIXTURES)('a truncated real GLB (RobotExpressive) too', async () => {
    const bytes = readFixture('characters/RobotExpressive.glb');
    expectRefused(await importGltf(bytes.subarray(0, 100_000)), 'import/truncated');
  });

  it('a glTF with no skin says there is no skeleton', async () => {
    const spec: GltfSpec = { nodes: [{ name: 'box', mesh: true }, { name: 'empty', children: [0] }] };
    expectRefused(await importGltf(toGltfJson(spec)), 'import/no-skin', 'no skin');
  });

  it('a file over the size cap says its size and the cap', async () => {
    const glb = toGlb(humanoidSpec().spec);
    expectRefused(await importGltf(glb, { maxBytes: 1024 }), 'import/too-large', `${glb.length} bytes`, '1.0 KiB');
    const big = new Uint8Array(64 * 1024 * 1024 + 1);
    expectRefused(await importGltf(big), 'import/too-large', '64.0 MiB', '67108865 bytes');
    expectRefused(await importVrma(big), 'import/too-large');
  });

  it('a VRM whose bone map names a node that does not exist', async () => {
    const r = await importGltf(vrm0((b) => { b[7].node = 999; }));
    expectRefused(r, 'import/vrm-unknown-node', 'leftHand', '999');
  });

  it('a VRM whose bone map lists a bone twice', async () => {
    expectRefused(await importGltf(vrm0((b) => { b.push({ bone: 'head', node: b[0].node + 30 }); })), 'import/vrm-duplicate-bone', 'head');
  });

  it('a VRM whose bone map gives one node to two bones', async () => {
    expectRefused(await importGltf(vrm0((b) => { b[6].node = b[5].node; })), 'import/vrm-shared-node', 'leftUpperArm', 'leftLowerArm');
  });

  it('a VRM 1.0 map with a missing node', async () => {
    const { spec, jointNode } = humanoidSpec();
    const humanBones = { hips: { node: jointNode('hips') }, head: { node: -1 } };
    const r = await importGltf(toGlb({ ...spec, extensions: { VRMC_vrm: { specVersion: '1.0', humanoid: { humanBones } } } }));
    expectRefused(r, 'import/vrm-unknown-node', 'head');
  });

  it('a sound VRM 0.x map is read, a bone name VRM does not know is only a warning', async () => {
    const r = await importGltf(vrm0((b) => { b.push({ bone: 'tail', node: b[0].node + 1 }); }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.report.format).toBe('vrm0');
    expect(r.mapping.method.leftHand).toBe('declared');
    expect(r.diagnostics.some((d) => d.code === 'import/vrm-unknown-bone' && d.severity === 'warning')).toBe(true);
  });

  it('bytes that are no glTF at all, and JSON that does not parse', async () => {
    expectRefused(await importGltf(new TextEncoder().encode('solid cube\nfacet normal 0 0 1')), 'import/not-gltf');
    expectRefused(await importGltf(new TextEncoder().encode('{"asset": {"version": "2.0"}, "nodes": [')), 'import/bad-json');
    expectRefused(await importGltf(new TextEncoder().encode('{"asset": {"version": "1.0"}}')), 'import/bad-json', '1.0');
  });

  it('a buffer in an external file', async () => {
    const { json } = buildGltf(humanoidSpec().spec);
    (json as { buffers?: unknown[] }).buffers = [{ byteLength: 4, uri: 'skeleton.bin' }];
    expectRefused(await importGltf(new TextEncoder().encode(JSON.stringify(json))), 'import/external-resource', 'skeleton.bin');
  });

  it('a node hierarchy with a cycle, or a skin joint that is no node', async () => {
    const cyc: GltfSpec = { nodes: [{ name: 'a', children: [1] }, { name: 'b', children: [0] }], skins: [[0, 1]] };
    expectRefused(await importGltf(toGltfJson(cyc)), 'import/bad-hierarchy', 'cycle');
    const skin: GltfSpec = { nodes: [{ name: 'a' }], skins: [[0, 7]] };
    expectRefused(await importGltf(toGltfJson(skin)), 'import/bad-skin', '7');
  });

  it('a VRM animation without its extension', async () => {
    expectRefused(await importVrma(toGlb(humanoidSpec().spec)), 'import/no-humanoid', 'VRMC_vrm_animation');
  });

  it('gives each problem its own code', async () => {
    const codes = new Set<string>();
    const glb = toGlb(humanoidSpec().spec);
    const results = [
      await importGltf(glb.subarray(0, 100)),
      await importGltf(toGltfJson({ nodes: [{ name: 'x' }] })),
      await importGltf(glb, { maxBytes: 10 }),
      await importGltf(vrm0((b) => { b[0].node = 500; })),
      await importGltf(vrm0((b) => { b.push({ ...b[0] }); })),
    ];
    for (const r of results) {
      expect(r.ok).toBe(false);
      codes.add(r.diagnostics.find((d) => d.severity === 'error')?.code ?? '');
    }
    expect(codes.size).toBe(results.length);
  });
});
