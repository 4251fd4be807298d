import { describe, expect, it } from 'vitest';
import { qFromAxisAngle } from '../../../src/core/math/index.ts';
import { computeRestInverseBind, computeSkinningMatrices, computeWorldMatrices, type HumanoidBoneName, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { BUILTIN_VARIANTS, createHumanoidModel, HumanoidVariantSchema, type HumanoidModel, type SkinnedMeshData } from '../../../src/assets/index.ts';

const models = BUILTIN_VARIANTS.map(createHumanoidModel);
const alex = models[0];

/** Skinned vertex positions for local rotations `localR` (rest translations). */
function skin(skeleton: SkeletonDef, mesh: SkinnedMeshData, localR: Float32Array): Float32Array {
  const n = skeleton.parents.length;
  const worldM = new Float32Array(16 * n), skinM = new Float32Array(16 * n);
  computeWorldMatrices(skeleton, skeleton.restT, localR, worldM, new Float32Array(16));
  computeSkinningMatrices(n, worldM, computeRestInverseBind(skeleton), skinM);
  const nv = mesh.positions.length / 3;
  const out = new Float32Array(3 * nv);
  for (let v = 0; v < nv; v++) {
    const x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1], z = mesh.positions[3 * v + 2];
    for (let i = 0; i < 4; i++) {
      const w = mesh.weights[4 * v + i];
      if (w === 0) continue;
      const m = 16 * mesh.joints[4 * v + i];
      out[3 * v] += w * (skinM[m] * x + skinM[m + 4] * y + skinM[m + 8] * z + skinM[m + 12]);
      out[3 * v + 1] += w * (skinM[m + 1] * x + skinM[m + 5] * y + skinM[m + 9] * z + skinM[m + 13]);
      out[3 * v + 2] += w * (skinM[m + 2] * x + skinM[m + 6] * y + skinM[m + 10] * z + skinM[m + 14]);
    }
  }
  return out;
}

/** The rest rotations with each listed bone turned about a unit axis by an angle in degrees. */
function turned(model: HumanoidModel, turns: readonly [HumanoidBoneName, number, number, number, number][]): Float32Array {
  const r = model.skeleton.restR.slice();
  for (const [bone, ax, ay, az, deg] of turns) qFromAxisAngle(r, 4 * model.skeleton.humanoid[bone]!, ax, ay, az, (deg * Math.PI) / 180);
  return r;
}

function extent(positions: Float32Array, axis: 0 | 1 | 2): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (let i = axis; i < positions.length; i += 3) {
    lo = Math.min(lo, positions[i]);
    hi = Math.max(hi, positions[i]);
  }
  return [lo, hi];
}

describe('the built-in humanoid mesh', () => {
  it('has skin weights that sum to 1, strongest first, on joints the skeleton has', () => {
    for (const { mesh, skeleton } of models) {
      const nv = mesh.positions.length / 3;
      for (let v = 0; v < nv; v++) {
        let sum = 0;
        for (let i = 0; i < 4; i++) {
          const w = mesh.weights[4 * v + i];
          expect(w).toBeGreaterThanOrEqual(0);
          if (i > 0) expect(w).toBeLessThanOrEqual(mesh.weights[4 * v + i - 1] + 1e-6);
          if (w > 0) expect(mesh.joints[4 * v + i]).toBeLessThan(skeleton.parents.length);
          sum += w;
        }
        expect(Math.abs(sum - 1)).toBeLessThan(1e-6);
      }
    }
  });

  it('has unit vertex normals and a triangle list within its vertices', () => {
    for (const { mesh } of models) {
      const nv = mesh.positions.length / 3;
      for (let v = 0; v < nv; v++) {
        const [x, y, z] = mesh.normals.subarray(3 * v, 3 * v + 3);
        expect(Math.abs(Math.hypot(x, y, z) - 1)).toBeLessThan(1e-5);
      }
      expect(mesh.indices.length % 3).toBe(0);
      expect(Math.max(...mesh.indices)).toBeLessThan(nv);
    }
  });

  it('stands with its soles on y = 0 and its crown at the variant height (within 1 cm)', () => {
    for (const { mesh, variant } of models) {
      const [lo, hi] = extent(mesh.positions, 1);
      expect(Math.abs(lo)).toBeLessThan(1e-6);
      expect(Math.abs(hi - variant.height)).toBeLessThan(0.01);
    }
  });

  it('is low-poly: a few thousand vertices, fewer than 65536', () => {
    for (const { mesh } of models) {
      expect(mesh.positions.length / 3).toBeGreaterThan(1000);
      expect(mesh.positions.length / 3).toBeLessThan(6000);
    }
  });

  it('blends two or more joints around the elbow and knee, so they bend smoothly', () => {
    const { mesh, skeleton } = alex;
    const elbow = skeleton.humanoid.leftLowerArm!, knee = skeleton.humanoid.leftLowerLeg!;
    const blended = (joint: number): number => {
      let n = 0;
      for (let v = 0; v < mesh.positions.length / 3; v++) {
        const has = [0, 1, 2, 3].some((i) => mesh.joints[4 * v + i] === joint && mesh.weights[4 * v + i] > 0.1 && mesh.weights[4 * v + i] < 0.9);
        if (has && mesh.weights[4 * v + 1] > 0.1) n++;
      }
      return n;
    };
    expect(blended(elbow)).toBeGreaterThanOrEqual(24);
    expect(blended(knee)).toBeGreaterThanOrEqual(24);
  });

  it('skins to its own rest positions in the rest pose', () => {
    const posed = skin(alex.skeleton, alex.mesh, alex.skeleton.restR);
    for (let i = 0; i < posed.length; i++) expect(Math.abs(posed[i] - alex.mesh.positions[i])).toBeLessThan(1e-5);
  });

  it('opens no crack where parts join when the legs and arms bend (coincident vertices stay together)', () => {
    const { mesh, skeleton } = alex;
    const r = turned(alex, [
      ['leftUpperLeg', 1, 0, 0, -70], ['rightUpperLeg', 1, 0, 0, 30], ['leftLowerLeg', 1, 0, 0, 80],
      ['leftUpperArm', 0, 0, 1, -75], ['leftLowerArm', 0, 1, 0, -60], ['spine', 1, 0, 0, 20],
    ]);
    const posed = skin(skeleton, mesh, r);
    const byPlace = new Map<string, number[]>();
    const P = mesh.positions;
    for (let v = 0; v < P.length / 3; v++) {
      const key = `${P[3 * v]},${P[3 * v + 1]},${P[3 * v + 2]}`;
      byPlace.set(key, [...(byPlace.get(key) ?? []), v]);
    }
    let pairs = 0;
    for (const list of byPlace.values()) {
      for (let i = 1; i < list.length; i++) {
        pairs++;
        const a = list[0], b = list[i];
        expect(Math.hypot(posed[3 * a] - posed[3 * b], posed[3 * a + 1] - posed[3 * b + 1], posed[3 * a + 2] - posed[3 * b + 2])).toBeLessThan(1e-6);
      }
    }
    // the trunk-leg join alone shares 2 x 12 points; colour seams add whole rings
    expect(pairs).toBeGreaterThan(40);
  });

  it('keeps a knee bent 90 degrees from collapsing: blended vertices keep over half their distance to the joint', () => {
    const { mesh, skeleton } = alex;
    const r = turned(alex, [['leftLowerLeg', 1, 0, 0, 90]]);
    const posed = skin(skeleton, mesh, r);
    const n = skeleton.parents.length;
    const worldM = new Float32Array(16 * n);
    computeWorldMatrices(skeleton, skeleton.restT, r, worldM, new Float32Array(16));
    const rest = new Float32Array(16 * n);
    computeWorldMatrices(skeleton, skeleton.restT, skeleton.restR, rest, new Float32Array(16));
    const knee = skeleton.humanoid.leftLowerLeg!, thigh = skeleton.humanoid.leftUpperLeg!;
    const k0 = [rest[16 * knee + 12], rest[16 * knee + 13], rest[16 * knee + 14]];
    const k1 = [worldM[16 * knee + 12], worldM[16 * knee + 13], worldM[16 * knee + 14]];
    let worst = Infinity, count = 0;
    for (let v = 0; v < vertexCount(mesh); v++) {
      const w = (j: number): number => [0, 1, 2, 3].reduce((s, i) => s + (mesh.joints[4 * v + i] === j ? mesh.weights[4 * v + i] : 0), 0);
      if (w(knee) < 0.2 || w(thigh) < 0.2) continue;
      count++;
      const d0 = Math.hypot(mesh.positions[3 * v] - k0[0], mesh.positions[3 * v + 1] - k0[1], mesh.positions[3 * v + 2] - k0[2]);
      const d1 = Math.hypot(posed[3 * v] - k1[0], posed[3 * v + 1] - k1[1], posed[3 * v + 2] - k1[2]);
      worst = Math.min(worst, d1 / d0);
    }
    expect(count).toBeGreaterThanOrEqual(24);
    expect(worst).toBeGreaterThan(0.5);
  });

  it('is the same, bit for bit, when built twice', () => {
    const again = createHumanoidModel(BUILTIN_VARIANTS[0]);
    for (const key of ['positions', 'normals', 'colors', 'joints', 'weights', 'indices'] as const) {
      expect(again.mesh[key]).toEqual(alex.mesh[key]);
    }
  });
});

function vertexCount(mesh: SkinnedMeshData): number {
  return mesh.positions.length / 3;
}

describe('BUILTIN_VARIANTS', () => {
  it('offers at least six valid variants with unique ids, heights 1.55 to 1.95 m and a child', () => {
    expect(BUILTIN_VARIANTS.length).toBeGreaterThanOrEqual(6);
    for (const v of BUILTIN_VARIANTS) expect(HumanoidVariantSchema.parse(v)).toEqual(v);
    expect(new Set(BUILTIN_VARIANTS.map((v) => v.id)).size).toBe(BUILTIN_VARIANTS.length);
    const adults = BUILTIN_VARIANTS.filter((v) => v.height >= 1.5);
    expect(Math.min(...adults.map((v) => v.height))).toBeLessThanOrEqual(1.65);
    expect(Math.max(...adults.map((v) => v.height))).toBeGreaterThanOrEqual(1.9);
    expect(BUILTIN_VARIANTS.some((v) => v.height < 1.4)).toBe(true);
  });

  it('makes every pair of variants differ in at least two visible ways', () => {
    const looks = (v: (typeof BUILTIN_VARIANTS)[number]): string[] => [
      `h${Math.round(v.height * 20)}`, `b${Math.round(v.build * 10)}`, v.colors.shirt, v.colors.trousers, v.colors.skin, v.hair, v.sleeves + v.legs,
    ];
    for (let i = 0; i < BUILTIN_VARIANTS.length; i++) {
      for (let k = i + 1; k < BUILTIN_VARIANTS.length; k++) {
        const a = looks(BUILTIN_VARIANTS[i]), b = looks(BUILTIN_VARIANTS[k]);
        expect(a.filter((x, n) => x !== b[n]).length).toBeGreaterThanOrEqual(2);
      }
    }
  });

  it('rejects a variant with a colour not written #rrggbb', () => {
    const bad = { ...BUILTIN_VARIANTS[0], colors: { ...BUILTIN_VARIANTS[0].colors, shirt: 'blue' } };
    expect(HumanoidVariantSchema.safeParse(bad).success).toBe(false);
  });
});
