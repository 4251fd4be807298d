/**
 * The locomotion blend space: target weights over the clip slots from the root's velocity
 * in the character's frame and its angular velocity, read from the clips' own metadata.
 *
 * Polar: the travelling clips are grouped by direction (walk and run forward, strafes left
 * and right, walk-backward); a velocity falls between two neighbouring directions and is
 * split between them by angle; inside each direction it is split by speed between the two
 * clips around it (idle below the slowest one; the fastest one above its speed, the
 * playback rate covering the rest). When slow and turning, part of the idle's weight goes
 * to the turn clip of that side.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { IDLE_SLOT, SLOT_COUNT } from './params.ts';

/** Two clips travelling within this angle (radians) count as the same direction. */
const SAME_DIRECTION = 0.26;
/** Below this speed (m/s) a clip does not travel, and a root stands. */
const STILL = 0.05;

/** What the blend space knows about the slots' clips. Bind-time data. */
export interface BlendSpace {
  /** Per slot: 1 when its clip was found. */
  readonly present: Uint8Array;
  /** Per slot: 1 when the clip is a cycle synchronized by the shared phase. */
  readonly cycle: Uint8Array;
  /** Per slot: character-frame velocity, left (x) and forward (z), 2 floats. */
  readonly velocity: Float64Array;
  /** Per slot: turning rate (rad/s) and duration (s). */
  readonly turnRate: Float64Array;
  readonly duration: Float64Array;
  /** Direction groups, sorted by angle: angle, first member, member count. */
  readonly groupAngle: Float64Array;
  readonly groupStart: Int8Array;
  readonly groupCount: Int8Array;
  nGroups: number;
  /** Group members (slot indices), each group's sorted by speed. */
  readonly members: Int8Array;
  /** Slot of the left (positive) and right (negative) turn clip, or -1. */
  turnLeft: number;
  turnRight: number;
}

/** Builds the blend space from the clips by slot (null where a clip is missing). Bind-time. */
export function createBlendSpace(clips: readonly (ClipDef | null)[], durations: readonly number[]): BlendSpace {
  const bs: BlendSpace = {
    present: new Uint8Array(SLOT_COUNT), cycle: new Uint8Array(SLOT_COUNT),
    velocity: new Float64Array(2 * SLOT_COUNT), turnRate: new Float64Array(SLOT_COUNT), duration: new Float64Array(SLOT_COUNT),
    groupAngle: new Float64Array(SLOT_COUNT), groupStart: new Int8Array(SLOT_COUNT), groupCount: new Int8Array(SLOT_COUNT),
    nGroups: 0, members: new Int8Array(SLOT_COUNT), turnLeft: -1, turnRight: -1,
  };
  const travelling: { slot: number; angle: number; speed: number }[] = [];
  for (let i = 0; i < SLOT_COUNT; i++) {
    const c = clips[i];
    if (!c) continue;
    bs.present[i] = 1;
    bs.duration[i] = durations[i];
    const vx = c.velocity?.[0] ?? 0, vz = c.velocity?.[2] ?? 0;
    bs.velocity[2 * i] = vx; bs.velocity[2 * i + 1] = vz;
    bs.turnRate[i] = c.turnRate ?? 0;
    const speed = Math.hypot(vx, vz);
    if (i !== IDLE_SLOT && c.loop && durations[i] > 0) bs.cycle[i] = 1;
    if (i === IDLE_SLOT) continue;
    if (speed > STILL) travelling.push({ slot: i, angle: Math.atan2(vx, vz), speed });
    else if (bs.turnRate[i] > 0 && bs.turnLeft < 0) bs.turnLeft = i;
    else if (bs.turnRate[i] < 0 && bs.turnRight < 0) bs.turnRight = i;
  }
  travelling.sort((a, b) => a.angle - b.angle || a.speed - b.speed);
  const groups: { angle: number; members: { slot: number; speed: number }[] }[] = [];
  for (const t of travelling) {
    const g = groups.find((x) => Math.abs(angleDiff(x.angle, t.angle)) < SAME_DIRECTION);
    if (g) g.members.push(t);
    else groups.push({ angle: t.angle, members: [t] });
  }
  let m = 0;
  groups.forEach((g, k) => {
    g.members.sort((a, b) => a.speed - b.speed);
    bs.groupAngle[k] = g.angle;
    bs.groupStart[k] = m;
    bs.groupCount[k] = g.members.length;
    for (const x of g.members) bs.members[m++] = x.slot;
  });
  bs.nGroups = groups.length;
  return bs;
}

/** a - b wrapped into (-pi, pi]. */
function angleDiff(a: number, b: number): number {
  let d = a - b;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d <= -Math.PI) d += 2 * Math.PI;
  return d;
}

/**
 * Writes the target weights (summing to 1 when any clip is present) into `out[0..7]`.
 * `io` holds the input: io[0] left velocity, io[1] forward velocity (m/s, character frame),
 * io[2] angular velocity (rad/s), io[3] turnMaxSpeed. Allocates: no.
 */
export function targetWeights(bs: BlendSpace, io: Float64Array, out: Float64Array): void {
  out.fill(0);
  const vx = io[0], vz = io[1], w = io[2], turnMax = io[3];
  const speed = Math.sqrt(vx * vx + vz * vz);
  let idle = 1;
  if (speed > 1e-4 && bs.nGroups > 0) {
    const theta = Math.atan2(vx, vz);
    const n = bs.nGroups, ga = bs.groupAngle;
    // the first group at or past theta (circularly) and the one before it
    let g1 = 0;
    while (g1 < n && ga[g1] < theta) g1++;
    if (g1 === n) g1 = 0;
    const g0 = g1 === 0 ? n - 1 : g1 - 1;
    let f = 0;
    if (g0 !== g1) {
      let span = ga[g1] - ga[g0];
      if (span <= 0) span += 2 * Math.PI;
      let into = theta - ga[g0];
      if (into < 0) into += 2 * Math.PI;
      f = into / span;
      f = f < 0 ? 0 : f > 1 ? 1 : f;
    }
    idle = splitBySpeed(bs, g0, speed, 1 - f, out) + (g0 !== g1 ? splitBySpeed(bs, g1, speed, f, out) : 0);
  }
  if (bs.present[IDLE_SLOT] === 1) {
    out[IDLE_SLOT] += idle;
  } else if (idle > 0) {
    // no idle clip: the slowest clip of the nearest direction (or any clip) stands in
    let stand = bs.nGroups > 0 ? bs.members[bs.groupStart[0]] : -1;
    if (stand < 0) for (let i = 0; i < SLOT_COUNT && stand < 0; i++) if (bs.present[i] === 1) stand = i;
    if (stand >= 0) out[stand] += idle;
  }
  // slow and turning: part of the idle's weight turns in place
  const turnSlot = w > 0 ? bs.turnLeft : bs.turnRight;
  if (turnSlot >= 0 && bs.present[IDLE_SLOT] === 1 && turnMax > 0) {
    let t = Math.abs(w) / Math.abs(bs.turnRate[turnSlot]);
    t = t > 1 ? 1 : t;
    let slow = 1 - speed / turnMax;
    slow = slow < 0 ? 0 : slow > 1 ? 1 : slow;
    const moved = out[IDLE_SLOT] * t * slow;
    out[IDLE_SLOT] -= moved;
    out[turnSlot] += moved;
  }
}

/**
 * Adds `share` of weight over group g's clips for `speed` into `out`; returns the part of
 * the share that goes to standing (below the slowest clip). Allocates: no.
 */
function splitBySpeed(bs: BlendSpace, g: number, speed: number, share: number, out: Float64Array): number {
  if (share <= 0) return 0;
  const start = bs.groupStart[g], count = bs.groupCount[g], vel = bs.velocity;
  let lo = -1, loSpeed = 0;
  for (let k = 0; k < count; k++) {
    const slot = bs.members[start + k];
    const s = Math.sqrt(vel[2 * slot] * vel[2 * slot] + vel[2 * slot + 1] * vel[2 * slot + 1]);
    if (speed <= s) {
      const f = (speed - loSpeed) / (s - loSpeed);
      out[slot] += share * f;
      if (lo < 0) return share * (1 - f);
      out[lo] += share * (1 - f);
      return 0;
    }
    lo = slot;
    loSpeed = s;
  }
  out[lo] += share;
  return 0;
}
