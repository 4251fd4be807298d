/**
 * Normalization: the correction that makes an imported skeleton stand +Y up, face +Z, in
 * metres, with its lowest foot on y = 0 and its hips over the origin. The height runs from
 * the lowest foot (the ankle less an ankle height, or the toes less a sole) to the head top
 * (the head joint plus a head-size estimate, or a joint or end node at the head's top);
 * 1.5 to 2.0 m is kept, anything else is rescaled to 1.75 m, and `heightM` overrides both.
 * A non-humanoid keeps its size and place (only `heightM` rescales it).
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { axisName, estimateBodyFrame, frameToCanonical, type BodyFrame, type BoneIndices } from './body-frame.ts';
import type { Correction } from './bake.ts';
import { humanoidIndices } from './mapping-result.ts';
import { createRig, descendantsOf } from './rig.ts';
import { DEFAULT_IMPORT_OPTIONS, type HumanoidMapping, type ImportReport } from './types.ts';

/** Head joint height over stature in the reference humanoid (1.60 of 1.75 m): the head top is above it by this share. */
const HEAD_ALLOWANCE = 1.75 / 1.6 - 1;
/** The ankle joint sits this share of the hips-to-ankle length above the sole; the toes this share. */
const ANKLE_SHARE = 0.1;
const TOES_SHARE = 0.04;

/** What normalization decided: the correction and the report fields it fills. */
export interface Normalization {
  readonly correction: Correction;
  readonly report: Omit<ImportReport, 'format' | 'lacks' | 'nJoints' | 'sourceUpAxis'>;
  /** The up direction found, in the file's scene frame (unit). */
  readonly up: readonly [number, number, number];
  readonly diagnostics: Diagnostic[];
}

/** Options that reach normalization. */
export interface NormalizeOptions {
  readonly heightM?: number;
  /** World positions (file frame, 3 each) of end nodes above the head joint, for the head top. */
  readonly headEnds?: Float64Array;
}

function rotate(q: readonly number[], v: readonly number[]): [number, number, number] {
  const [qx, qy, qz, qw] = q;
  const tx = 2 * (qy * v[2] - qz * v[1]), ty = 2 * (qz * v[0] - qx * v[2]), tz = 2 * (qx * v[1] - qy * v[0]);
  return [v[0] + qw * tx + qy * tz - qz * ty, v[1] + qw * ty + qz * tx - qx * tz, v[2] + qw * tz + qx * ty - qy * tx];
}

function unitsOf(height: number): ImportReport['units'] {
  for (const [unit, k] of [['m', 1], ['dm', 10], ['cm', 100], ['mm', 1000]] as const) {
    if (height >= 1.2 * k && height <= 2.3 * k) return unit;
  }
  return 'unknown';
}

/** Arm angle below horizontal (degrees, mean of the arms found) in the corrected frame. */
function armAngle(p: (j: number) => [number, number, number], b: BoneIndices): number {
  let sum = 0, k = 0;
  for (const [u, l] of [[b.leftUpperArm, b.leftLowerArm ?? b.leftHand], [b.rightUpperArm, b.rightLowerArm ?? b.rightHand]] as const) {
    if (u === undefined || l === undefined) continue;
    const a = p(u), c = p(l);
    const dx = c[0] - a[0], dy = c[1] - a[1], dz = c[2] - a[2];
    const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (!(len > 0)) continue;
    sum += (Math.asin(Math.max(-1, Math.min(1, -dy / len))) * 180) / Math.PI;
    k++;
  }
  return k > 0 ? sum / k : NaN;
}

/** Decides the correction for a skeleton (in its file frame) and its mapping. */
export function computeNormalization(raw: SkeletonDef, mapping: HumanoidMapping, options: NormalizeOptions = {}): Normalization {
  const rig = createRig(raw);
  const b = humanoidIndices(raw, mapping);
  const frame: BodyFrame = mapping.isHumanoid ? estimateBodyFrame(rig, b) : { up: [0, 1, 0], forward: [0, 0, 1], facingFrom: 'default' };
  const rotation = frameToCanonical(frame);
  const rotated: [number, number, number][] = [];
  for (let j = 0; j < rig.n; j++) rotated.push(rotate(rotation, [rig.w[3 * j], rig.w[3 * j + 1], rig.w[3 * j + 2]]));
  const p = (j: number): [number, number, number] => rotated[j];
  const y = (j: number | undefined): number => (j === undefined ? NaN : rotated[j][1]);
  let lowest = Infinity, highest = -Infinity;
  for (let j = 0; j < rig.n; j++) { lowest = Math.min(lowest, rotated[j][1]); highest = Math.max(highest, rotated[j][1]); }
  let floor = lowest, top = highest;
  if (mapping.isHumanoid) {
    const feet = [b.leftFoot, b.rightFoot].filter((j): j is number => j !== undefined);
    const toes = [b.leftToes, b.rightToes].filter((j): j is number => j !== undefined);
    if (feet.length > 0 && b.hips !== undefined) {
      const footY = Math.min(...feet.map(y));
      const legLen = Math.max(0, y(b.hips) - footY);
      floor = footY - ANKLE_SHARE * legLen;
      if (toes.length > 0) floor = Math.min(floor, Math.min(...toes.map(y)) - TOES_SHARE * legLen);
      // a heel or sole joint lower still
      for (const f of feet) {
        const below = descendantsOf(rig, f);
        for (let j = 0; j < rig.n; j++) if (below[j]) floor = Math.min(floor, rotated[j][1]);
      }
    }
    const head = b.head ?? b.neck;
    if (head !== undefined) {
      const headY = y(head);
      const allowance = HEAD_ALLOWANCE * Math.max(0, headY - floor);
      let subtreeTop = -Infinity;
      const below = descendantsOf(rig, head);
      for (let j = 0; j < rig.n; j++) if (below[j]) subtreeTop = Math.max(subtreeTop, rotated[j][1]);
      const ends = options.headEnds;
      if (ends) for (let k = 0; k + 2 < ends.length; k += 3) subtreeTop = Math.max(subtreeTop, rotate(rotation, [ends[k], ends[k + 1], ends[k + 2]])[1]);
      top = subtreeTop > headY + 0.5 * allowance ? subtreeTop : headY + allowance;
    }
  }
  const height = top - floor;
  const [lo, hi] = DEFAULT_IMPORT_OPTIONS.plausibleHeightM;
  let scale = 1;
  let rescaled = false;
  const diagnostics: Diagnostic[] = [];
  if (options.heightM !== undefined && options.heightM > 0 && height > 0) {
    scale = options.heightM / height;
    rescaled = true;
    diagnostics.push(diagnostic('import/rescaled', [], `Scaled from ${height.toPrecision(4)} file units to the requested ${options.heightM} m.`));
  } else if (mapping.isHumanoid && height > 0 && (height < lo || height > hi)) {
    scale = DEFAULT_IMPORT_OPTIONS.defaultHeightM / height;
    rescaled = true;
    diagnostics.push(diagnostic('import/rescaled', [], `The standing height is ${height.toPrecision(4)} file units, outside ${lo}-${hi} m; rescaled to ${DEFAULT_IMPORT_OPTIONS.defaultHeightM} m (x${scale.toPrecision(4)}).`));
  }
  // A humanoid is set on the floor with its hips over the origin; anything else stays put.
  const centre = b.hips;
  const offset: [number, number, number] = centre === undefined || !mapping.isHumanoid
    ? [0, 0, 0] : [-scale * p(centre)[0], -scale * floor, -scale * p(centre)[2]];
  const upAxis = axisName(frame.up), forwardAxis = axisName(frame.forward);
  if (upAxis !== '+Y' || forwardAxis !== '+Z') {
    diagnostics.push(diagnostic('import/reoriented', [], `Turned to stand +Y up and face +Z: up was ${upAxis}, forward ${forwardAxis} (facing from ${frame.facingFrom}).`));
  }
  const angle = armAngle(p, b);
  const restPose = Number.isNaN(angle) ? 'unknown' : angle < 20 ? 'T-pose' : angle < 70 ? 'A-pose' : 'arms-down';
  return {
    correction: { rotation, scale, offset },
    up: frame.up,
    report: {
      heightM: height * scale, originalHeight: height, rescaled, scale, correction: { rotation, scale, offset }, units: mapping.isHumanoid ? unitsOf(height) : 'unknown',
      upAxis, forwardAxis, facingFrom: frame.facingFrom, armAngleDeg: angle, restPose,
    },
    diagnostics,
  };
}

/**
 * The standing height of a skeleton as it stands (its own units and up axis found from the
 * mapping), measured the way import measures it: lowest foot to head top. For skeletons
 * that were not imported here (BVH). Bind-time.
 */
export function standingHeight(skeleton: SkeletonDef, mapping: HumanoidMapping): number {
  return computeNormalization(skeleton, mapping).report.originalHeight;
}

