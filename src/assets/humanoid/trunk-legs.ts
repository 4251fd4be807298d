/**
 * The trunk and legs of the built-in humanoid as one seamless surface ("trousers"
 * topology): the torso tube ends at crotch level in a 16-point ring; a crotch bridge of
 * three points runs from its front centre to its back centre, splitting it into two loops,
 * and each leg tube starts from one loop. The join shares positions, influences and (through
 * one smoothing group) normals, so neither a crease nor a crack shows where the legs meet the
 * pelvis, at rest or bent.
 *
 * Around the pelvis the weights move from the hips to each upper leg with the height and
 * the side ({@link lowerBodyInfluences}); above it the spine chain, below it the leg chain.
 */
import { chainInfluences, type Influences, type Rgb } from './mesh-builder.ts';
import type { V3 } from './proportions.ts';
import { addTube, jointOf, scaleRows, sided, stationsFrom, type PartContext, type Side, type StationRow } from './tube.ts';

/** The smoothing group the trunk and legs share. */
const GROUP = 'trunk';

/** Torso, crotch up to the collar: [y, half width, half depth, 0, centre z]. */
const TORSO: readonly StationRow[] = [
  [0.475, 0.1, 0.064, 0, -0.002],
  [0.5, 0.1, 0.066, 0, -0.004],
  [0.53, 0.099, 0.066, 0, -0.003],
  [0.56, 0.095, 0.063, 0, 0.0],
  [0.6, 0.087, 0.058, 0, 0.004],
  [0.63, 0.083, 0.057, 0, 0.006],
  [0.67, 0.087, 0.061, 0, 0.007],
  [0.71, 0.094, 0.066, 0, 0.008],
  [0.75, 0.097, 0.065, 0, 0.005],
  [0.78, 0.097, 0.059, 0, 0.0],
  [0.8, 0.095, 0.054, 0, -0.004],
  [0.815, 0.088, 0.048, 0, -0.006],
  [0.827, 0.07, 0.041, 0, -0.006],
  [0.836, 0.045, 0.035, 0, -0.005],
];

/** Leg below the crotch, from the hip joint down: [at, radius x, radius z, 0, offset z]. */
const LEG: readonly StationRow[] = [
  [0.08, 0.05, 0.054, 0, 0.004],
  [0.125, 0.047, 0.049, 0, 0.003],
  [0.175, 0.042, 0.043, 0, 0.002],
  [0.215, 0.037, 0.038, 0, 0.001],
  [0.23, 0.035, 0.036, 0, 0],
  [0.24, 0.034, 0.035, 0, 0],
  [0.255, 0.034, 0.035, 0, -0.002],
  [0.28, 0.035, 0.037, 0, -0.006],
  [0.315, 0.036, 0.039, 0, -0.008],
  [0.365, 0.031, 0.033, 0, -0.005],
  [0.415, 0.025, 0.026, 0, -0.002],
  [0.455, 0.021, 0.022, 0, 0],
  [0.48, 0.021, 0.022, 0, 0],
];

/** Where the belt runs (reference units) and where shorts end (below the hip joint). */
const BELT = [0.578, 0.592] as const;
const SHORTS_END = 0.17;
/** The pelvis's weights reach from this height (all hips) down to the next (all upper leg). */
const PELVIS_BLEND = [0.535, 0.43] as const;

function smoothstep(a: number, b: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
}

/**
 * Weights of a point of the pelvis or upper thigh: the upper legs' share grows from 0 at
 * the hip joints' height to 1 at mid-thigh, split between the sides by x (half and half on
 * the midline), or all to `side` when given (a leg's own rings).
 */
export function lowerBodyInfluences(ctx: PartContext, p: V3, side?: Side): Influences {
  const B = ctx.proportions.body;
  const u = 1 - smoothstep(PELVIS_BLEND[1] * B, PELVIS_BLEND[0] * B, p[1]);
  const left = side === undefined ? Math.min(1, Math.max(0, 0.5 + p[0] / (0.06 * B))) : side === 1 ? 1 : 0;
  return [[jointOf(ctx, 'hips'), 1 - u], [jointOf(ctx, 'leftUpperLeg'), u * left], [jointOf(ctx, 'rightUpperLeg'), u * (1 - left)]];
}

/** Adds the torso and both legs. */
export function addTrunkAndLegs(ctx: PartContext): void {
  const bottom = addTorso(ctx);
  for (const side of [1, -1] as const) addLeg(ctx, side, bottom);
}

/** Adds the torso (open at the bottom); returns its bottom ring's points. */
function addTorso(ctx: PartContext): readonly V3[] {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const g = ctx.girth;
  const rows = scaleRows(TORSO, B, ctx.proportions.build * g, g);
  const [beltLow, beltHigh] = [BELT[0] * B, BELT[1] * B];
  const color = (y: number): Rgb => (y < beltLow ? ctx.colors.trousers : y < beltHigh ? ctx.colors.belt : ctx.colors.shirt);
  const stops = [
    { joint: jointOf(ctx, 'hips'), at: 0, half: 0 },
    { joint: jointOf(ctx, 'spine'), at: m.spine[1], half: 0.03 * B },
    { joint: jointOf(ctx, 'chest'), at: m.chest[1], half: 0.035 * B },
    { joint: jointOf(ctx, 'upperChest'), at: m.upperChest[1], half: 0.035 * B },
    { joint: jointOf(ctx, 'neck'), at: m.neck[1] - 0.004 * B, half: 0.01 * B },
  ];
  const stations = stationsFrom(rows, color, (y) => chainInfluences(y, stops), [beltLow, beltHigh]);
  const pelvisTop = PELVIS_BLEND[0] * B;
  const rings = addTube(ctx.builder, { origin: [0, 0, 0], t: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1] }, stations, {
    segments: 16, exponent: 2.3, endCap: 0.842 * B, group: GROUP,
    pointInfluences: (p) => (p[1] < pelvisTop ? lowerBodyInfluences(ctx, p) : chainInfluences(p[1], stops)),
  });
  return rings[0].points;
}

/**
 * Adds one leg from the torso's bottom ring (`bottom`, 16 points, point 0 at +x, 4 at the
 * front centre, 12 at the back centre): its first ring is that ring's half on this side
 * plus the crotch bridge, and every later ring keeps those points' angles about the leg.
 */
function addLeg(ctx: PartContext, side: Side, bottom: readonly V3[]): void {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const g = ctx.girth;
  const shorts = ctx.legs === 'shorts';
  const front = bottom[4], back = bottom[12];
  const yc = front[1] - 0.012 * B;
  const bridge: V3[] = [
    [0, front[1] - 0.009 * B, front[2] * 0.5],
    [0, yc, (front[2] + back[2]) * 0.5],
    [0, back[1] - 0.009 * B, back[2] * 0.5],
  ];
  // this side's half of the ring, from back to front around the outside, then the bridge back
  const half = side === 1 ? [12, 13, 14, 15, 0, 1, 2, 3, 4] : [4, 5, 6, 7, 8, 9, 10, 11, 12];
  const first: V3[] = [...half.map((k) => bottom[k]), ...(side === 1 ? bridge : [...bridge].reverse())];
  const legX = m.upperLeg[0] * side;
  const angles = first.map((p) => Math.atan2(p[2], p[0] - legX));
  const hipY = m.upperLeg[1];
  const junctionAt = hipY - bottom[0][1];
  const maxOuter = Math.abs(bottom[0][0]) * 1.02;
  const end = SHORTS_END * B;
  const color = (at: number): Rgb => (!shorts || at < end ? ctx.colors.trousers : ctx.colors.skin);
  const stops = [
    { joint: jointOf(ctx, sided('UpperLeg', side)), at: -1, half: 0 },
    { joint: jointOf(ctx, sided('LowerLeg', side)), at: hipY - m.lowerLeg[1], half: 0.028 * B },
    { joint: jointOf(ctx, sided('Foot', side)), at: hipY - m.foot[1], half: 0.015 * B },
  ];
  const rows = scaleRows(LEG, B, g, g).map(([at, ru, rv, , dv]): StationRow => {
    const k = !shorts || at < end ? 1.03 : 1;
    const flare = !shorts && at > 0.44 * B ? 1.12 : 1;
    return [at, ru * k * flare, rv * k * flare, 0, dv];
  });
  const stations = stationsFrom(rows, color, () => [], shorts ? [end] : []);
  const thighTop = PELVIS_BLEND[1] * B;
  const rings = [{ points: first, color: ctx.colors.trousers, influences: first.map((p) => lowerBodyInfluences(ctx, p)) }];
  for (const s of stations) {
    if (s.at <= junctionAt) continue;
    // keep the inner thighs apart and the outer side within the hips
    let ru = s.ru;
    const ax = Math.abs(legX);
    if (ax + ru > maxOuter && s.at < 0.2 * B) ru = Math.max(0.6 * ru, maxOuter - ax);
    const du = Math.max(0, ru - 0.95 * ax);
    const c: V3 = [legX + side * du, hipY - s.at, s.dv ?? 0];
    const points = angles.map((a): V3 => [c[0] + Math.cos(a) * ru, c[1], c[2] + Math.sin(a) * s.rv]);
    const influences = points.map((p) => (p[1] > thighTop ? lowerBodyInfluences(ctx, p, side) : chainInfluences(s.at, stops)));
    rings.push({ points, color: s.color, influences });
  }
  const last = rings[rings.length - 1].points;
  let cx = 0, cz = 0;
  for (const p of last) { cx += p[0] / last.length; cz += p[2] / last.length; }
  ctx.builder.surface(rings, { endPole: [cx, hipY - 0.495 * B, cz], group: GROUP });
}
