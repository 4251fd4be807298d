/**
 * Body proportions of the built-in humanoid, from anthropometric ratios of standing height
 * (Drillis and Contini's segment table, as in Winter's "Biomechanics and Motor Control of
 * Human Movement"): chin at 0.87 H, shoulder joints at 0.81 H, hip joints at 0.525 H, knees
 * at 0.285 H, ankles at 0.045 H, upper arm 0.186 H, forearm 0.146 H, hand 0.108 H, foot
 * 0.15 H long. One table feeds both the skeleton and the mesh, so the two always agree.
 *
 * Everything below the chin is written in reference units (fractions of an adult's height,
 * whose head is 0.13 H) and multiplied by {@link Proportions.body}; the head is written in
 * fractions of the head's own height (chin to crown). A larger head ratio (a child's) thus
 * shrinks the body under it, and the crown stays at the standing height.
 */

/** A point or offset in metres, x y z (Y up, the body facing +Z, its left at +X). */
export type V3 = readonly [number, number, number];

/** Options shared by the skeleton and the mesh. */
export interface ProportionOptions {
  /** Standing height, sole to crown, in metres. Default 1.75. */
  height?: number;
  /** Shoulder and hip width factor, 0.8 to 1.3. Default 1. */
  build?: number;
  /** Head height (chin to crown) as a fraction of the standing height. Default 0.13 (an adult). */
  headRatio?: number;
}

/** Defaults of {@link ProportionOptions}. */
export const PROPORTION_DEFAULTS = { height: 1.75, build: 1, headRatio: 0.13 } as const;

/** The adult reference: the chin's height as a fraction of the standing height. */
const REFERENCE_CHIN = 0.87;

/** Resolved proportions: the scales the skeleton and mesh builders multiply by. */
export interface Proportions {
  readonly height: number;
  readonly build: number;
  readonly headRatio: number;
  /** Metres per reference unit below the chin (the adult's height for an adult). */
  readonly body: number;
  /** Head height, chin to crown, in metres. */
  readonly head: number;
  /** Height of the chin above the soles, metres. */
  readonly chinY: number;
}

/**
 * Resolves `options` against the defaults; throws (a programmer error) when a value is out
 * of range: height 0.5 to 2.5 m, build 0.8 to 1.3, head ratio 0.1 to 0.25.
 */
export function resolveProportions(options: ProportionOptions = {}): Proportions {
  const height = options.height ?? PROPORTION_DEFAULTS.height;
  const build = options.build ?? PROPORTION_DEFAULTS.build;
  const headRatio = options.headRatio ?? PROPORTION_DEFAULTS.headRatio;
  if (!(height >= 0.5 && height <= 2.5)) throw new Error(`[humanoid] height ${height} m is outside 0.5..2.5`);
  if (!(build >= 0.8 && build <= 1.3)) throw new Error(`[humanoid] build ${build} is outside 0.8..1.3`);
  if (!(headRatio >= 0.1 && headRatio <= 0.25)) throw new Error(`[humanoid] head ratio ${headRatio} is outside 0.1..0.25`);
  const head = height * headRatio;
  const chinY = height - head;
  return { height, build, headRatio, body: chinY / REFERENCE_CHIN, head, chinY };
}

/**
 * The model-space rest positions of the humanoid's left-side and middle landmarks (joints
 * and the tips that close the mesh), in metres. The right side mirrors x.
 */
export interface Landmarks {
  readonly hips: V3;
  readonly spine: V3;
  readonly chest: V3;
  readonly upperChest: V3;
  readonly neck: V3;
  readonly head: V3;
  readonly eye: V3;
  readonly crown: V3;
  readonly shoulder: V3;
  readonly upperArm: V3;
  readonly lowerArm: V3;
  readonly hand: V3;
  readonly thumbProximal: V3;
  readonly thumbDistal: V3;
  readonly thumbTip: V3;
  readonly indexProximal: V3;
  readonly indexIntermediate: V3;
  readonly indexTip: V3;
  readonly middleProximal: V3;
  readonly middleIntermediate: V3;
  readonly middleTip: V3;
  readonly upperLeg: V3;
  readonly lowerLeg: V3;
  readonly foot: V3;
  readonly toes: V3;
  readonly toeTip: V3;
  readonly heel: V3;
}

function add(a: V3, b: V3): V3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** Landmarks of the body resolved by {@link resolveProportions}. */
export function computeLandmarks(p: Proportions): Landmarks {
  const B = p.body;
  const w = p.build;
  const hh = p.head;
  const v = (x: number, y: number, z: number): V3 => [x * B, y * B, z * B];
  const hand = v(0.1 * w + 0.186 + 0.146, 0.81, 0);
  const thumbProximal = add(hand, v(0.016, -0.008, 0.017));
  const thumbDistal = add(thumbProximal, v(0.017, -0.003, 0.015));
  const indexProximal = add(hand, v(0.058, 0, 0.014));
  const indexIntermediate = add(indexProximal, v(0.026, 0, 0));
  const middleProximal = add(hand, v(0.059, 0, -0.01));
  const middleIntermediate = add(middleProximal, v(0.028, 0, 0));
  const foot = v(0.05 * w, 0.045, 0);
  return {
    hips: v(0, 0.555, 0),
    spine: v(0, 0.605, 0),
    chest: v(0, 0.67, 0),
    upperChest: v(0, 0.74, 0),
    neck: v(0, 0.83, 0),
    head: [0, p.chinY + 0.22 * hh, 0],
    eye: [0.14 * hh, p.chinY + 0.6 * hh, 0.4 * hh],
    crown: [0, p.height, 0],
    shoulder: v(0.015 * w, 0.8, 0),
    upperArm: v(0.1 * w, 0.81, 0),
    lowerArm: v(0.1 * w + 0.186, 0.81, 0),
    hand,
    thumbProximal,
    thumbDistal,
    thumbTip: add(thumbDistal, v(0.015, -0.002, 0.011)),
    indexProximal,
    indexIntermediate,
    indexTip: add(indexIntermediate, v(0.024, 0, 0)),
    middleProximal,
    middleIntermediate,
    middleTip: add(middleIntermediate, v(0.025, 0, 0)),
    upperLeg: v(0.05 * w, 0.525, 0),
    lowerLeg: v(0.05 * w, 0.285, 0),
    foot,
    toes: [foot[0], 0.012 * B, 0.075 * B],
    toeTip: [foot[0], 0.012 * B, 0.113 * B],
    heel: [foot[0], 0.02 * B, -0.04 * B],
  };
}
