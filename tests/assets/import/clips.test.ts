import { describe, expect, it } from 'vitest';
import { importGltf, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { clipDuration } from '../../../src/core/clip/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { buildGltf, toGlb, type ChannelSpec, type GltfSpec, type NodeSpec } from './gltf-builder.ts';

const S = Math.SQRT1_2;
/** Rotation by `deg` degrees about +Z, x y z w. */
const rotZ = (deg: number): number[] => [0, 0, Math.sin((deg * Math.PI) / 360), Math.cos((deg * Math.PI) / 360)];

/** A three-node file: armature (non-joint) -> root joint -> child joint, skinned on the two joints. */
function chain(channels: ChannelSpec[][], extra: Partial<GltfSpec> = {}, armature: Partial<NodeSpec> = {}): GltfSpec {
  return {
    nodes: [
      { name: 'Armature', children: [1], ...armature },
      { name: 'root', children: [2], t: [0, 1, 0] },
      { name: 'child', t: [0, 0.5, 0] },
    ],
    skins: [[1, 2]],
    animations: channels.map((c, i) => ({ name: `a${i}`, channels: c })),
    ...extra,
  };
}

async function run(spec: GltfSpec | Uint8Array, options: Parameters<typeof importGltf>[1] = {}): Promise<ImportSuccess> {
  const r = await importGltf(spec instanceof Uint8Array ? spec : toGlb(spec), options);
  if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join('; '));
  return r;
}

const times24 = Array.from({ length: 25 }, (_, k) => k / 24);

describe('clip resampling', () => {
  it('keeps a uniform 24 Hz source at 24 Hz, key for key', async () => {
    const values = times24.flatMap((_, k) => rotZ(3 * k));
    const r = await run(chain([[{ node: 2, path: 'rotation', times: times24, values }]]));
    const clip = r.clips[0];
    expect(clip.fps).toBe(24);
    expect(clip.nFrames).toBe(25);
    expect(clip.joints).toEqual(['child']);
    expect(clip.t).toBeUndefined();
    for (let k = 0; k < 25; k++) expect(quatAngleDeg(clip.r, 4 * k, values, 4 * k)).toBeLessThan(1e-3);
  });

  it('resamples uneven keys at 30 Hz over exactly the span, slerping between keys', async () => {
    const r = await run(chain([[{ node: 2, path: 'rotation', times: [0, 0.1, 0.9], values: [...rotZ(0), ...rotZ(10), ...rotZ(90)] }]]));
    const clip = r.clips[0];
    expect(clip.nFrames).toBe(28); // 0.9 s * 30 = 27 steps
    expect(Math.abs(clipDuration(clip) - 0.9)).toBeLessThan(1e-6);
    // halfway between 0.1 s and 0.9 s (0.5 s, frame 15) the angle is halfway, 50 degrees
    expect(quatAngleDeg(clip.r, 4 * 15, rotZ(50), 0)).toBeLessThan(0.01);
  });

  it('holds STEP keys and follows CUBICSPLINE tangents', async () => {
    const step: ChannelSpec = { node: 2, path: 'rotation', times: [0, 0.5, 1], values: [...rotZ(0), ...rotZ(40), ...rotZ(80)], interpolation: 'STEP' };
    // translation with zero tangents: the Hermite midpoint is the plain midpoint
    const cubic: ChannelSpec = { node: 1, path: 'translation', times: [0, 1], values: [0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0], interpolation: 'CUBICSPLINE' };
    const r = await run(chain([[step], [cubic]]), { fps: 10 });
    const [a, b] = r.clips;
    expect(a.nFrames).toBe(11);
    expect(quatAngleDeg(a.r, 4 * 4, rotZ(0), 0)).toBeLessThan(1e-3); // 0.4 s: still the first key
    expect(quatAngleDeg(a.r, 4 * 6, rotZ(40), 0)).toBeLessThan(1e-3);
    expect(b.joints).toEqual(['root']);
    expect(b.t?.[3 * 5 + 1]).toBeCloseTo(2, 5);
  });

  it('scales translation channels by the node scales above them', async () => {
    const r = await run(chain([[{ node: 1, path: 'translation', times: [0, 1], values: [0, 100, 0, 0, 150, 50] }]], {}, { s: [0.01, 0.01, 0.01] }), { heightM: undefined });
    const clip = r.clips[0];
    expect(clip.joints).toEqual(['root']);
    const t = clip.t as Float32Array;
    const last = 3 * (clip.nFrames - 1);
    expect(t[last + 1] - t[1]).toBeCloseTo(0.5, 5);
    expect(t[last + 2] - t[2]).toBeCloseTo(0.5, 5);
  });

  it('folds an animated node between joints into the joint below it', async () => {
    const spec: GltfSpec = {
      nodes: [
        { name: 'root', children: [1], t: [0, 1, 0] },
        { name: 'helper', children: [2] },
        { name: 'child', t: [0, 0.5, 0] },
      ],
      skins: [[0, 2]],
      animations: [{ name: 'swing', channels: [{ node: 1, path: 'rotation', times: [0, 1], values: [...rotZ(0), ...rotZ(90)] }] }],
    };
    const r = await run(spec);
    const clip = r.clips[0];
    expect(clip.joints).toEqual(['child']);
    expect(clip.t).toBeDefined();
    expect(quatAngleDeg(clip.r, 4 * (clip.nFrames - 1), rotZ(90), 0)).toBeLessThan(1e-3);
  });

  it('warns once about scale channels, notes weights, and leaves out clips that move no joint', async () => {
    const scale: ChannelSpec = { node: 2, path: 'scale', times: [0, 1], values: [1, 1, 1, 2, 2, 2] };
    const rot: ChannelSpec = { node: 2, path: 'rotation', times: [0, 1], values: [...rotZ(0), ...rotZ(20)] };
    const weights: ChannelSpec = { node: 3, path: 'weights', times: [0, 1], values: [0, 1] };
    const spec = chain([[scale, rot], [scale, rot], [weights]]);
    spec.nodes.push({ name: 'mesh', mesh: true });
    const r = await run(spec);
    expect(r.clips.map((c) => c.name)).toEqual(['a0', 'a1']);
    expect(r.diagnostics.filter((d) => d.code === 'import/scale-ignored')).toHaveLength(1);
    expect(r.diagnostics.filter((d) => d.code === 'import/weights-ignored')).toHaveLength(1);
    expect(r.diagnostics.filter((d) => d.code === 'import/empty-clip')).toHaveLength(1);
  });

  it('names clips uniquely, and an unnamed lone clip after the file', async () => {
    const rot: ChannelSpec = { node: 2, path: 'rotation', times: [0, 1], values: [...rotZ(0), ...rotZ(20)] };
    const twice = chain([[rot], [rot]]);
    (twice.animations as { name?: string }[]).forEach((a) => { a.name = 'Walk'; });
    expect((await run(twice)).clips.map((c) => c.name)).toEqual(['Walk', 'Walk_2']);
    const lone = chain([[rot]]);
    delete (lone.animations as { name?: string }[])[0].name;
    expect((await run(lone, { fileName: 'motions/wave_hello.glb' })).clips[0].name).toBe('wave_hello');
  });

  it('marks a clip that ends where it starts as looping', async () => {
    const there = times24.map((_, k) => rotZ(40 * Math.sin((2 * Math.PI * k) / 24)));
    const away = times24.map((_, k) => rotZ(3 * k));
    const r = await run(chain([[{ node: 2, path: 'rotation', times: times24, values: there.flat() }], [{ node: 2, path: 'rotation', times: times24, values: away.flat() }]]));
    expect(r.clips.map((c) => c.loop)).toEqual([true, false]);
  });

  it('skips an unreadable channel with a diagnostic and keeps the rest', async () => {
    const { json, bin } = buildGltf(chain([[
      { node: 2, path: 'rotation', times: [0, 1], values: [...rotZ(0), ...rotZ(20)] },
      { node: 1, path: 'translation', times: [0, 1], values: [0, 1, 0, 0, 2, 0] },
    ]]));
    (json.accessors as { count: number }[])[3].count = 1000; // the translation output runs past its buffer
    const text = JSON.stringify({ ...json, buffers: [{ byteLength: bin.byteLength, uri: `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}` }] });
    const r = await run(new TextEncoder().encode(text));
    expect(r.clips[0].joints).toEqual(['child']);
    expect(r.diagnostics.some((d) => d.code === 'import/channel-skipped')).toBe(true);
  });

  it('keeps rest translations in metres in the skeleton: child 0.5 m above the root', async () => {
    const r = await run(chain([[]], {}, { r: [S, 0, 0, S], s: [2, 2, 2] }));
    // the armature turned the chain to +Z and doubled it; the skeleton keeps the doubled length
    expect(Math.hypot(r.skeleton.restT[3], r.skeleton.restT[4], r.skeleton.restT[5])).toBeCloseTo(1, 5);
  });
});
