/**
 * The coordinate frame of a BVH file: which way is up and what the unit is. BVH says
 * neither; both are read off the rest skeleton. Import-time code: allocates.
 *
 * - Up axis: the direction from the hips to the head (by joint names), when both are found;
 *   otherwise Z counts as up only when the skeleton is more than twice as tall along Z as
 *   along Y. A Z-up file is turned to Y-up by -90 degrees about X ((x, y, z) -> (x, z, -y)),
 *   which also turns a Z-up file's -Y forward into +Z.
 * - Unit: the rest skeleton's extent along the up axis (End Sites included). Over 500 units
 *   it is read as millimetres, over 5 as centimetres, else metres; everything is scaled to
 *   metres.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { qRotateVec3 } from '../../core/math/index.ts';
import type { BvhNode } from './bvh-document.ts';
import { parseBoneName } from '../import/index.ts';

/** How file coordinates become model coordinates: p_model = scale * rotate(rotation, p_file). */
export interface BvhFrame {
  /** Metres per file unit. */
  readonly scale: number;
  /** x y z w; identity for a Y-up file. */
  readonly rotation: Float64Array;
  /** The rest skeleton's height in file units (extent along the up axis). */
  readonly heightInFileUnits: number;
  readonly diagnostics: readonly Diagnostic[];
}

const SQRT_HALF = Math.SQRT1_2;

/** Rest positions of every node in file units and axes (identity rest rotations). */
export function restPositions(nodes: readonly BvhNode[]): Float64Array {
  const pos = new Float64Array(3 * nodes.length);
  for (let i = 0; i < nodes.length; i++) {
    const p = nodes[i].parent;
    const o = nodes[i].offset;
    pos[3 * i] = o[0] + (p >= 0 ? pos[3 * p] : 0);
    pos[3 * i + 1] = o[1] + (p >= 0 ? pos[3 * p + 1] : 0);
    pos[3 * i + 2] = o[2] + (p >= 0 ? pos[3 * p + 2] : 0);
  }
  return pos;
}

function extent(pos: Float64Array, axis: number): number {
  let lo = Infinity, hi = -Infinity;
  for (let i = axis; i < pos.length; i += 3) {
    if (pos[i] < lo) lo = pos[i];
    if (pos[i] > hi) hi = pos[i];
  }
  return hi > lo ? hi - lo : 0;
}

/** The up direction as +1 / -1 along 'y' or 'z', or 'other'. */
function detectUp(nodes: readonly BvhNode[], pos: Float64Array): { axis: 'y' | 'z' | 'other'; sign: number; how: string } {
  let hips = -1, head = -1;
  const headLike = ['head', 'neck', 'upperChest', 'chest'];
  let headRank = headLike.length;
  for (let i = 0; i < nodes.length; i++) {
    if (nodes[i].isEndSite) continue;
    const kind = parseBoneName(nodes[i].name).kind;
    if (kind === 'hips' && hips < 0) hips = i;
    const rank = kind === null ? -1 : headLike.indexOf(kind);
    if (rank >= 0 && rank < headRank) { head = i; headRank = rank; }
  }
  if (hips >= 0 && head >= 0) {
    const d = [pos[3 * head] - pos[3 * hips], pos[3 * head + 1] - pos[3 * hips + 1], pos[3 * head + 2] - pos[3 * hips + 2]];
    const ax = Math.abs(d[0]), ay = Math.abs(d[1]), az = Math.abs(d[2]);
    const how = `the spine (${nodes[hips].name} to ${nodes[head].name})`;
    if (ay >= ax && ay >= az) return { axis: d[1] > 0 ? 'y' : 'other', sign: Math.sign(d[1]), how };
    if (az >= ax) return { axis: 'z', sign: Math.sign(d[2]), how };
    return { axis: 'other', sign: 1, how };
  }
  const ey = extent(pos, 1), ez = extent(pos, 2);
  return ez > 2 * ey ? { axis: 'z', sign: 1, how: 'the skeleton extents' } : { axis: 'y', sign: 1, how: 'default' };
}

/**
 * Detects the up axis and unit of a parsed hierarchy. `unitScale` (metres per file unit),
 * when given, replaces the unit detection.
 */
export function detectBvhFrame(nodes: readonly BvhNode[], unitScale?: number): BvhFrame {
  const diagnostics: Diagnostic[] = [];
  const pos = restPositions(nodes);
  const up = detectUp(nodes, pos);
  const rotation = Float64Array.of(0, 0, 0, 1);
  if (up.axis === 'z') {
    // +Z up: -90 degrees about X takes +Z to +Y; -Z up: +90 degrees.
    rotation.set(up.sign >= 0 ? [-SQRT_HALF, 0, 0, SQRT_HALF] : [SQRT_HALF, 0, 0, SQRT_HALF]);
    diagnostics.push(diagnostic('bvh/up-axis', [], `The skeleton is ${up.sign >= 0 ? '+' : '-'}Z-up (from ${up.how}); it was turned to Y-up.`));
  } else if (up.axis === 'other') {
    diagnostics.push(diagnostic('bvh/unusual-up-axis', [], `The skeleton's up direction (from ${up.how}) is neither +Y nor Z; it was left as it is.`));
  }
  const heightInFileUnits = up.axis === 'z' ? extent(pos, 2) : extent(pos, 1);
  let scale: number;
  if (unitScale !== undefined && unitScale > 0 && Number.isFinite(unitScale)) {
    scale = unitScale;
    diagnostics.push(diagnostic('bvh/units', [], `Offsets scaled by ${unitScale} as asked; the skeleton is ${(heightInFileUnits * scale).toFixed(2)} m tall.`));
  } else {
    const unit = heightInFileUnits > 500 ? 'millimetres' : heightInFileUnits > 5 ? 'centimetres' : 'metres';
    scale = unit === 'millimetres' ? 0.001 : unit === 'centimetres' ? 0.01 : 1;
    diagnostics.push(diagnostic('bvh/units', [], `The skeleton is ${heightInFileUnits.toPrecision(4)} units tall: read as ${unit}${scale !== 1 ? `, scaled by ${scale}` : ''} to ${(heightInFileUnits * scale).toFixed(2)} m.`));
  }
  return { scale, rotation, heightInFileUnits, diagnostics };
}

/** out = scale * rotation(v), for a file-space vector (x, y, z). Allocates: no. */
export function toModel(frame: BvhFrame, x: number, y: number, z: number, out: Float64Array, o: number): void {
  out[o] = x; out[o + 1] = y; out[o + 2] = z;
  qRotateVec3(out, o, frame.rotation, 0, out, o);
  out[o] *= frame.scale; out[o + 1] *= frame.scale; out[o + 2] *= frame.scale;
}
