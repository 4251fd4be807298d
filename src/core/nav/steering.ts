/**
 * The velocity each moving agent asks of its navigator: follow the path's corners, slow
 * down within the arrive radius of the last goal, pass oncoming and standing agents on the
 * side that already separates them (the right when they are dead ahead, as people do), and
 * side-step while a deadlock is being resolved. The navigator then does predictive
 * avoidance (Detour) or local separation (the simple one) on top.
 */
import { NAV_CORNER_OFFMESH, type Navigator } from './navigator.ts';
import { NAV_ARRIVED, NAV_LINK, NAV_MOVING, NAV_WAITING, type NavAgents } from './nav-agents.ts';
import type { SpatialGrid } from './spatial-grid.ts';

/** Options of the steering rules. */
export interface SteeringConfig {
  /** A corner counts as reached this close, metres (at least 1.5 agent radii). */
  readonly cornerReach: number;
  /** How far ahead oncoming or standing agents are looked for, metres. */
  readonly passLookahead: number;
  /** Lateral clearance wanted beyond touching when passing, metres. */
  readonly passMargin: number;
  /** Strength of the passing bias, as a fraction of top speed. */
  readonly passWeight: number;
  /** Slowest approach speed near the last goal, as a fraction of top speed. */
  readonly minApproachSpeed: number;
  /** While side-stepping: sideways and forward speed, as fractions of top speed. */
  readonly sidestepSide: number;
  readonly sidestepForward: number;
  /** Speed of an arrived agent stepping aside or back to its spot, as a fraction of top speed. */
  readonly yieldSpeed: number;
}

/** Defaults of {@link SteeringConfig}. */
export const steeringDefaults: SteeringConfig = {
  cornerReach: 0.5, passLookahead: 3, passMargin: 0.25, passWeight: 0.6, minApproachSpeed: 0.15,
  sidestepSide: 0.8, sidestepForward: 0.2, yieldSpeed: 0.5,
};

/** Scratch for the steering pass. */
export interface SteeringScratch {
  readonly near: Int32Array;
  /** Two points (6 floats) for line-of-sight tests. */
  readonly line: Float64Array;
}

/** Makes the scratch. */
export function createSteeringScratch(): SteeringScratch {
  return { near: new Int32Array(256), line: new Float64Array(6) };
}

/**
 * Moves agent i's cursor past corners it has reached (or passed, with a clear line to the
 * next one); returns true when the agent reached the start of an off-mesh link, in which case
 * the layer starts the traversal. Allocates: no.
 */
export function advanceCorners(a: NavAgents, i: number, nav: Navigator, cfg: SteeringConfig, s: SteeringScratch): boolean {
  const n = a.nCorners[i];
  const base = a.maxCorners * i;
  const reach = cfg.cornerReach > 1.5 * a.radius[i] ? cfg.cornerReach : 1.5 * a.radius[i];
  const px = a.pos[3 * i], pz = a.pos[3 * i + 2];
  while (a.cursor[i] < n - 1) {
    const k = a.cursor[i];
    const o = 3 * (base + k);
    const dx = px - a.corners[o], dz = pz - a.corners[o + 2];
    const d2 = dx * dx + dz * dz;
    if ((a.cornerFlags[base + k] & NAV_CORNER_OFFMESH) !== 0) return d2 < reach * reach;
    if (d2 < reach * reach) { a.cursor[i] = k + 1; continue; }
    // Passed the corner (ahead of it along the next leg) with the next corner in sight.
    const ex = a.corners[o + 3] - a.corners[o], ez = a.corners[o + 5] - a.corners[o + 2];
    if (d2 < 4 * reach * reach && dx * ex + dz * ez > 0) {
      s.line[0] = px; s.line[1] = a.pos[3 * i + 1]; s.line[2] = pz;
      s.line[3] = a.corners[o + 3]; s.line[4] = a.corners[o + 4]; s.line[5] = a.corners[o + 5];
      if (nav.isWalkableLine(s.line, 0, s.line, 3)) { a.cursor[i] = k + 1; continue; }
    }
    break;
  }
  return false;
}

/**
 * An arrived agent stays where it stopped: it walks back when pushed more than its stop
 * radius away, and while it makes room for a stalled agent (sidestepTime > 0) it steps along
 * yieldDir, then holds its new spot. Allocates: no.
 */
function holdStation(a: NavAgents, i: number, cfg: SteeringConfig, clock: { readonly dt: number }): void {
  const dt = clock.dt;
  const o = 3 * i;
  const vmax = a.maxSpeed[i];
  if (a.sidestepTime[i] > 0) {
    a.sidestepTime[i] -= dt;
    a.pref[o] = a.yieldDir[o] * cfg.yieldSpeed * vmax;
    a.pref[o + 2] = a.yieldDir[o + 2] * cfg.yieldSpeed * vmax;
    if (a.sidestepTime[i] <= 0) { a.goal[o] = a.pos[o]; a.goal[o + 1] = a.pos[o + 1]; a.goal[o + 2] = a.pos[o + 2]; }
    return;
  }
  const dx = a.goal[o] - a.pos[o], dz = a.goal[o + 2] - a.pos[o + 2];
  const d = Math.sqrt(dx * dx + dz * dz);
  if (d <= a.stopRadius[i]) return;
  const speed = d < cfg.yieldSpeed * vmax ? d : cfg.yieldSpeed * vmax;
  a.pref[o] = (dx / d) * speed;
  a.pref[o + 2] = (dz / d) * speed;
}

/**
 * Writes agent i's preferred velocity into a.pref. `isLastGoal` says whether the path ends
 * at its last goal (then it slows down on arrival). Allocates: no.
 */
export function preferredVelocity(a: NavAgents, i: number, isLastGoal: boolean, grid: SpatialGrid, cfg: SteeringConfig, s: SteeringScratch, clock: { readonly dt: number }): void {
  const dt = clock.dt;
  const o3 = 3 * i;
  a.pref[o3] = 0; a.pref[o3 + 1] = 0; a.pref[o3 + 2] = 0;
  if (a.status[i] === NAV_ARRIVED) { holdStation(a, i, cfg, clock); return; }
  if ((a.status[i] !== NAV_MOVING && a.status[i] !== NAV_WAITING) || a.nCorners[i] === 0) return;
  const k = a.cursor[i];
  const co = 3 * (a.maxCorners * i + k);
  const px = a.pos[o3], pz = a.pos[o3 + 2];
  let dx = a.corners[co] - px, dz = a.corners[co + 2] - pz;
  const d = Math.sqrt(dx * dx + dz * dz);
  if (d < 1e-6) return;
  dx /= d; dz /= d;
  const vmax = a.maxSpeed[i];
  let speed = vmax;
  if (isLastGoal && k === a.nCorners[i] - 1) {
    const ramp = d / a.arriveRadius[i];
    const floor = cfg.minApproachSpeed;
    speed = vmax * (ramp < floor ? floor : ramp > 1 ? 1 : ramp);
  }
  // Right of the walking direction (x, z): (-dz, dx).
  const rx = -dz, rz = dx;
  let vx = dx * speed, vz = dz * speed;
  if (a.sidestepTime[i] > 0) {
    a.sidestepTime[i] -= dt;
    const side = a.sidestepSign[i] * cfg.sidestepSide * vmax;
    vx = dx * cfg.sidestepForward * vmax + rx * side;
    vz = dz * cfg.sidestepForward * vmax + rz * side;
  } else {
    let lateral = 0;
    const nn = grid.queryAround(i, s.near);
    const look = cfg.passLookahead;
    for (let q = 0; q < nn; q++) {
      const j = s.near[q];
      if (j === i || a.status[j] === NAV_LINK) continue;
      const ox = a.pos[3 * j] - px, oz = a.pos[3 * j + 2] - pz;
      const along = ox * dx + oz * dz;
      if (along <= 0 || along > look) continue;
      const lat = ox * rx + oz * rz;
      const clear = a.radius[i] + a.radius[j] + cfg.passMargin;
      if (lat >= clear || lat <= -clear) continue;
      // Oncoming (walking toward us) or standing still: pass it; followers are left alone.
      const vjAlong = a.vel[3 * j] * dx + a.vel[3 * j + 2] * dz;
      const vj2 = a.vel[3 * j] * a.vel[3 * j] + a.vel[3 * j + 2] * a.vel[3 * j + 2];
      const standing = vj2 < 0.04 * vmax * vmax || a.status[j] === NAV_ARRIVED;
      if (!(vjAlong < -0.2 * vmax) && !standing) continue;
      // Steer away from the side it is on; dead ahead, keep right.
      const sign = lat > 0.05 ? -1 : lat < -0.05 ? 1 : 1;
      const urgency = (1 - (lat < 0 ? -lat : lat) / clear) * (1 - along / look);
      lateral += sign * urgency;
    }
    if (lateral !== 0) {
      const l = (lateral > 1 ? 1 : lateral < -1 ? -1 : lateral) * cfg.passWeight * speed;
      vx += rx * l;
      vz += rz * l;
    }
  }
  const v = Math.sqrt(vx * vx + vz * vz);
  const cap = speed > vmax ? vmax : speed;
  if (v > cap && v > 0) { vx *= cap / v; vz *= cap / v; }
  a.pref[o3] = vx;
  a.pref[o3 + 2] = vz;
}
