/**
 * The hands of the built-in humanoid, palms down in the T-pose: a palm, a thumb pointing
 * forward and out, an index finger, and one block standing for the middle, ring and little
 * fingers (the skeleton's merged finger chain, on the middle finger's bones).
 */
import { chainInfluences } from './mesh-builder.ts';
import type { V3 } from './proportions.ts';
import { addTube, jointOf, mx, sided, type PartContext, type Side, type StationRow } from './tube.ts';

/** Palm, wrist to knuckles: [at, half thickness, half width, 0, offset z]. */
const PALM: readonly StationRow[] = [
  [-0.006, 0.011, 0.017, 0, 0.001],
  [0.008, 0.0125, 0.023, 0, 0.002],
  [0.03, 0.0125, 0.027, 0, 0.002],
  [0.05, 0.011, 0.027, 0, 0.001],
  [0.06, 0.009, 0.025, 0, 0],
];

/** The merged finger block from the middle knuckle: [at, half thickness, half width, 0, offset z]. */
const FINGERS: readonly StationRow[] = [
  [-0.01, 0.0085, 0.018, 0, -0.004],
  [0.0, 0.0088, 0.018, 0, -0.004],
  [0.014, 0.008, 0.0172, 0, -0.004],
  [0.028, 0.0075, 0.0162, 0, -0.004],
  [0.04, 0.0068, 0.015, 0, -0.004],
  [0.05, 0.006, 0.0128, 0, -0.004],
];

/** The index finger from its knuckle. */
const INDEX: readonly StationRow[] = [
  [-0.008, 0.0075, 0.0078],
  [0.0, 0.0078, 0.008],
  [0.013, 0.007, 0.0072],
  [0.026, 0.0066, 0.0068],
  [0.038, 0.006, 0.006],
  [0.046, 0.0052, 0.0052],
];

/** The thumb from its base joint, along its first bone. */
const THUMB: readonly StationRow[] = [
  [-0.012, 0.0088, 0.0095],
  [0.0, 0.0095, 0.0098],
  [0.012, 0.0086, 0.0088],
  [0.023, 0.008, 0.008],
  [0.034, 0.0075, 0.0075],
  [0.042, 0.0066, 0.0066],
];

function normalize(v: V3): V3 {
  const l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

function cross(a: V3, b: V3): V3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function distance(a: V3, b: V3): number {
  return Math.sqrt((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2);
}

/** Adds one hand: palm, finger block, index finger and thumb. */
export function addHand(ctx: PartContext, side: Side): void {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const skin = ctx.colors.skin;
  const scale = (rows: readonly StationRow[]): StationRow[] =>
    rows.map(([at, ru, rv, du, dv]) => [at * B, ru * B, rv * B, (du ?? 0) * B, (dv ?? 0) * B]);
  const hand = jointOf(ctx, sided('Hand', side));
  const along: V3 = [side, 0, 0];
  const tube = (origin: V3, t: V3, u: V3, rows: StationRow[], stops: { joint: number; at: number; half: number }[], seg: number, exponent: number): void => {
    const stations = rows.map(([at, ru, rv, du, dv]) => ({ at, ru, rv, du, dv, color: skin, influences: chainInfluences(at, stops) }));
    const v = normalize(cross(t, u));
    const last = rows[rows.length - 1][0];
    addTube(ctx.builder, { origin, t, u, v: [v[0] * side, v[1] * side, v[2] * side] }, stations, {
      segments: seg, exponent, startCap: rows[0][0] - 0.004 * B, endCap: last + 0.004 * B,
    });
  };
  // palm: v must be +z for the offsets in the tables (cross(x, y) = z; mirrored by side)
  tube(mx(m.hand, side), along, [0, 1, 0], scale(PALM), [
    { joint: jointOf(ctx, sided('LowerArm', side)), at: -1, half: 0 },
    { joint: hand, at: -0.002 * B, half: 0.01 * B },
  ], 12, 3);
  tube(mx(m.middleProximal, side), along, [0, 1, 0], scale(FINGERS), [
    { joint: hand, at: -1, half: 0 },
    { joint: jointOf(ctx, sided('MiddleProximal', side)), at: 0, half: 0.006 * B },
    { joint: jointOf(ctx, sided('MiddleIntermediate', side)), at: m.middleIntermediate[0] - m.middleProximal[0], half: 0.006 * B },
  ], 12, 3);
  tube(mx(m.indexProximal, side), along, [0, 1, 0], scale(INDEX), [
    { joint: hand, at: -1, half: 0 },
    { joint: jointOf(ctx, sided('IndexProximal', side)), at: 0, half: 0.006 * B },
    { joint: jointOf(ctx, sided('IndexIntermediate', side)), at: m.indexIntermediate[0] - m.indexProximal[0], half: 0.006 * B },
  ], 8, 2);
  const t = normalize(mx([m.thumbDistal[0] - m.thumbProximal[0], m.thumbDistal[1] - m.thumbProximal[1], m.thumbDistal[2] - m.thumbProximal[2]], side));
  const up: V3 = [0, 1, 0];
  const dot = up[0] * t[0] + up[1] * t[1] + up[2] * t[2];
  const u = normalize([up[0] - t[0] * dot, up[1] - t[1] * dot, up[2] - t[2] * dot]);
  tube(mx(m.thumbProximal, side), t, u, scale(THUMB), [
    { joint: hand, at: -1, half: 0 },
    { joint: jointOf(ctx, sided('ThumbProximal', side)), at: -0.004 * B, half: 0.008 * B },
    { joint: jointOf(ctx, sided('ThumbDistal', side)), at: distance(m.thumbProximal, m.thumbDistal), half: 0.006 * B },
  ], 8, 2);
}
