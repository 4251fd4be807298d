/**
 * The shoes and arms of the built-in humanoid, as tubes through station tables (the trunk
 * and legs are in trunk-legs.ts). Table values are in reference units (fractions of an
 * adult's height) and scale with the proportions; `at` runs along each part's axis from
 * the joint it starts at. Weights blend neighbouring joints over a few centimetres around
 * each joint (chainInfluences), so elbows and knees bend smoothly.
 */
import { chainInfluences, type Rgb } from './mesh-builder.ts';
import { addTube, jointOf, mx, scaleRows, sided, stationsFrom, type PartContext, type Side, type StationRow } from './tube.ts';

/** Shoe, heel to toe: [z, half width, half height, offset x (outwards), centre y]; centre y = half height keeps the sole at 0. */
const SHOE: readonly StationRow[] = [
  [-0.041, 0.017, 0.019, 0.0, 0.019],
  [-0.032, 0.022, 0.025, 0.0, 0.025],
  [-0.01, 0.025, 0.03, 0.001, 0.03],
  [0.02, 0.027, 0.026, 0.002, 0.026],
  [0.05, 0.03, 0.019, 0.003, 0.019],
  [0.075, 0.031, 0.016, 0.003, 0.016],
  [0.095, 0.029, 0.013, 0.002, 0.013],
  [0.108, 0.024, 0.01, 0.001, 0.01],
];

/** Adds one shoe; the sole's lowest points lie exactly at y = 0. */
export function addShoe(ctx: PartContext, side: Side): void {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const rows = scaleRows(SHOE, B, Math.sqrt(ctx.girth), 1);
  const stops = [
    { joint: jointOf(ctx, sided('Foot', side)), at: -1, half: 0 },
    { joint: jointOf(ctx, sided('Toes', side)), at: m.toes[2], half: 0.012 * B },
  ];
  const stations = stationsFrom(rows, () => ctx.colors.shoes, (at) => chainInfluences(at, stops));
  addTube(ctx.builder, { origin: [m.foot[0] * side, 0, 0], t: [0, 0, 1], u: [side, 0, 0], v: [0, 1, 0] }, stations, {
    segments: 12, exponent: 3, startCap: -0.045 * B, endCap: 0.113 * B,
  });
}

/** Arm, from the shoulder joint out: [at, radius y, radius z, offset y, offset z]. */
const ARM: readonly StationRow[] = [
  [-0.05, 0.022, 0.026, -0.006, 0],
  [-0.03, 0.027, 0.031, -0.005, 0],
  [-0.015, 0.029, 0.033, -0.004, 0],
  [0.0, 0.03, 0.033, -0.003, 0],
  [0.015, 0.03, 0.032, -0.002, 0],
  [0.03, 0.029, 0.031, -0.001, 0],
  [0.045, 0.029, 0.03, -0.001, 0],
  [0.07, 0.028, 0.029, -0.001, 0],
  [0.12, 0.025, 0.026, -0.001, 0],
  [0.16, 0.023, 0.024, 0, 0],
  [0.176, 0.022, 0.023, 0, 0],
  [0.186, 0.021, 0.022, 0, 0],
  [0.198, 0.022, 0.024, 0, 0],
  [0.22, 0.024, 0.026, 0, 0.001],
  [0.255, 0.022, 0.025, 0, 0.001],
  [0.29, 0.018, 0.022, 0, 0.001],
  [0.318, 0.015, 0.02, 0, 0.001],
  [0.33, 0.014, 0.019, 0, 0.001],
];

/** Where short sleeves end and where long ones do (reference units from the shoulder joint). */
const SLEEVE_END = { short: 0.08, long: 0.305 } as const;

/** Adds one arm (sleeve and bare skin), wrist to shoulder. */
export function addArm(ctx: PartContext, side: Side): void {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const g = ctx.girth;
  const end = SLEEVE_END[ctx.sleeves] * B;
  const rows = scaleRows(ARM, B, g, g).map(([at, ru, rv, du, dv]): StationRow => {
    const k = at < end ? 1.04 : 1;
    return [at, ru * k, rv * k, du, dv];
  });
  const color = (at: number): Rgb => (at < end ? ctx.colors.shirt : ctx.colors.skin);
  const x0 = m.upperArm[0];
  const stops = [
    { joint: jointOf(ctx, sided('Shoulder', side)), at: -1, half: 0 },
    { joint: jointOf(ctx, sided('UpperArm', side)), at: 0.0, half: 0.03 * B },
    { joint: jointOf(ctx, sided('LowerArm', side)), at: m.lowerArm[0] - x0, half: 0.022 * B },
    { joint: jointOf(ctx, sided('Hand', side)), at: m.hand[0] - x0 - 0.004 * B, half: 0.01 * B },
  ];
  const stations = stationsFrom(rows, color, (at) => chainInfluences(at, stops), [end]);
  addTube(ctx.builder, { origin: mx(m.upperArm, side), t: [side, 0, 0], u: [0, 1, 0], v: [0, 0, 1] }, stations, {
    segments: 12, startCap: -0.058 * B, endCap: 0.336 * B,
  });
}
