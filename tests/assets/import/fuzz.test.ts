/**
 * Property tests: random byte mutations, truncations and JSON number swaps of small files
 * never make import throw or hang; every call returns a result, and a refusal carries an error.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { importGltf, importVrma, type ImportResult } from '../../../src/assets/import/index.ts';
import { HAS_FIXTURES, readFixture } from './fixtures.ts';
import { buildGltf, humanoidSpec, toGlb, type ChannelSpec, type GltfSpec } from './gltf-builder.ts';

/** Longest one import may take on these small files before it counts as a hang. */
const MAX_MS = 3000;

async function timed(run: () => Promise<ImportResult>): Promise<ImportResult> {
  const t0 = performance.now();
  const r = await run();
  expect(performance.now() - t0).toBeLessThan(MAX_MS);
  expect(typeof r.ok).toBe('boolean');
  if (!r.ok) expect(r.diagnostics.some((d) => d.severity === 'error')).toBe(true);
  return r;
}

const mutation = (length: number) => fc.record({
  cut: fc.option(fc.nat({ max: length }), { nil: undefined }),
  edits: fc.array(fc.record({ at: fc.nat({ max: Math.max(0, length - 1) }), value: fc.integer({ min: 0, max: 255 }) }), { maxLength: 24 }),
});

function mutate(bytes: Uint8Array, m: { cut?: number; edits: { at: number; value: number }[] }): Uint8Array {
  const out = bytes.slice(0, m.cut ?? bytes.length);
  for (const e of m.edits) if (e.at < out.length) out[e.at] = e.value;
  return out;
}

/** A small animated humanoid, always available. */
function smallSpec(): GltfSpec {
  const { spec, jointNode } = humanoidSpec();
  const times = [0, 0.5, 1];
  const channels: ChannelSpec[] = [
    { node: jointNode('hips'), path: 'translation', times, values: [0, 0.99, 0, 0, 1.02, 0.1, 0, 0.99, 0.2] },
    { node: jointNode('leftUpperArm'), path: 'rotation', times, values: [0, 0, 0, 1, 0, 0, 0.38, 0.92, 0, 0, 0, 1], interpolation: 'STEP' },
    { node: jointNode('head'), path: 'scale', times, values: [1, 1, 1, 1.1, 1.1, 1.1, 1, 1, 1] },
  ];
  return { ...spec, animations: [{ name: 'bob', channels }] };
}

/** Every numeric leaf of a JSON value, as paths. */
function numberPaths(v: unknown, path: (string | number)[] = [], out: (string | number)[][] = []): (string | number)[][] {
  if (typeof v === 'number') out.push(path);
  else if (Array.isArray(v)) v.forEach((x, i) => numberPaths(x, [...path, i], out));
  else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) numberPaths(x, [...path, k], out);
  return out;
}

describe('import never throws and never hangs', () => {
  const glb = toGlb(smallSpec());

  it('on mutated and truncated GLB bytes', async () => {
    await fc.assert(fc.asyncProperty(mutation(glb.length), async (m) => {
      await timed(() => importGltf(mutate(glb, m)));
    }), { seed: 20240601, numRuns: 250 });
  });

  it('on glTF JSON whose numbers (indices, counts, offsets, transforms) are swapped for others', async () => {
    const { json, bin } = buildGltf(smallSpec());
    const data = `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}`;
    const paths = numberPaths(json);
    const swap = fc.array(fc.record({
      at: fc.nat({ max: paths.length - 1 }),
      value: fc.oneof(fc.integer({ min: -3, max: 40 }), fc.integer({ min: -2_000_000_000, max: 2_000_000_000 }), fc.double(), fc.constant(Number.NaN)),
    }), { minLength: 1, maxLength: 6 });
    await fc.assert(fc.asyncProperty(swap, async (swaps) => {
      const doc = structuredClone(json) as Record<string, unknown>;
      for (const s of swaps) {
        const path = paths[s.at];
        let o = doc as Record<string | number, unknown>;
        for (let i = 0; i < path.length - 1; i++) o = o[path[i]] as Record<string | number, unknown>;
        o[path[path.length - 1]] = s.value;
      }
      (doc.buffers as { uri?: string }[])[0].uri = data;
      await timed(() => importGltf(new TextEncoder().encode(JSON.stringify(doc))));
    }), { seed: 7, numRuns: 300 });
  });

  it.skipIf(!HAS_FIXTURES)('on mutated and truncated SimpleSkin.gltf, sphere.vrm and idle_loop.vrma', async () => {
    const simple = readFixture('characters/SimpleSkin.gltf');
    const sphere = readFixture('characters/sphere.vrm');
    const vrma = readFixture('motion/idle_loop.vrma');
    await fc.assert(fc.asyncProperty(mutation(simple.length), async (m) => { await timed(() => importGltf(mutate(simple, m))); }), { seed: 1, numRuns: 150 });
    await fc.assert(fc.asyncProperty(mutation(sphere.length), async (m) => { await timed(() => importGltf(mutate(sphere, m))); }), { seed: 2, numRuns: 60 });
    await fc.assert(fc.asyncProperty(mutation(vrma.length), async (m) => { await timed(() => importVrma(mutate(vrma, m))); }), { seed: 3, numRuns: 30 });
  });
});
