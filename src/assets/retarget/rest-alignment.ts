/**
 * Rest alignment: for each bone both skeletons have, the world rotation C that turns the
 * target's rest bone direction (joint to its aim child) onto the source's. Two T-poses
 * whose limbs differ by a few degrees (or a T-pose and an A-pose) then still transfer
 * directions, not just deltas. The shortest arc is used, so the twist about the bone stays
 * as the rests have it. Bake-time code: allocates.
 */
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';

const FINGERS = ['Thumb', 'Index', 'Middle', 'Ring', 'Little'] as const;

function buildAimTable(): Map<HumanoidBoneName, readonly HumanoidBoneName[]> {
  const table = new Map<string, string[]>([
    ['spine', ['chest', 'upperChest', 'neck']],
    ['chest', ['upperChest', 'neck']],
    ['upperChest', ['neck']],
    ['neck', ['head']],
  ]);
  for (const side of ['left', 'right']) {
    table.set(`${side}Shoulder`, [`${side}UpperArm`]);
    table.set(`${side}UpperArm`, [`${side}LowerArm`]);
    table.set(`${side}LowerArm`, [`${side}Hand`]);
    table.set(`${side}Hand`, [`${side}MiddleProximal`, `${side}IndexProximal`, `${side}RingProximal`]);
    table.set(`${side}UpperLeg`, [`${side}LowerLeg`]);
    table.set(`${side}LowerLeg`, [`${side}Foot`]);
    table.set(`${side}Foot`, [`${side}Toes`]);
    for (const f of FINGERS) {
      const chain = f === 'Thumb' ? ['Metacarpal', 'Proximal', 'Distal'] : ['Proximal', 'Intermediate', 'Distal'];
      for (let i = 0; i < chain.length - 1; i++) table.set(`${side}${f}${chain[i]}`, chain.slice(i + 1).map((c) => `${side}${f}${c}`));
    }
  }
  return table as Map<HumanoidBoneName, readonly HumanoidBoneName[]>;
}

/**
 * For each bone, the bones further down its chain, nearest first, whose direction from it
 * defines the bone's direction. The hips, head, toes and last phalanges have none: their
 * rests are compared as they are.
 */
export const AIM_CHILDREN: ReadonlyMap<HumanoidBoneName, readonly HumanoidBoneName[]> = buildAimTable();

/**
 * out = the shortest-arc rotation turning unit vector a onto unit vector b (float64). For
 * opposite vectors it turns by 180 degrees about an axis perpendicular to a.
 */
export function shortestArc(out: Float64Array, a: ArrayLike<number>, b: ArrayLike<number>): void {
  shortestArcAt(out, 0, a, 0, b, 0);
}

/** {@link shortestArc} on offsets: out[o..o+4] turns unit a[ao..ao+3] onto unit b[bo..bo+3]. Allocates: no. */
export function shortestArcAt(out: Float64Array, o: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): void {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], bx = b[bo], by = b[bo + 1], bz = b[bo + 2];
  const d = ax * bx + ay * by + az * bz;
  let x = ay * bz - az * by;
  let y = az * bx - ax * bz;
  let z = ax * by - ay * bx;
  let w = 1 + d;
  if (w < 1e-9) {
    // opposite: any axis perpendicular to a
    if (Math.abs(ax) < 0.9) { x = 0; y = az; z = -ay; } else { x = -az; y = 0; z = ax; }
    w = 0;
  }
  const len = Math.sqrt(x * x + y * y + z * z + w * w);
  out[o] = x / len; out[o + 1] = y / len; out[o + 2] = z / len; out[o + 3] = w / len;
}

/** Unit direction from joint i to joint k in a world-position array (3 per joint); false if degenerate. */
export function direction(out: Float64Array, worldT: Float64Array, i: number, k: number): boolean {
  const x = worldT[3 * k] - worldT[3 * i], y = worldT[3 * k + 1] - worldT[3 * i + 1], z = worldT[3 * k + 2] - worldT[3 * i + 2];
  const len = Math.sqrt(x * x + y * y + z * z);
  if (!(len > 1e-9)) return false;
  out[0] = x / len; out[1] = y / len; out[2] = z / len;
  return true;
}
