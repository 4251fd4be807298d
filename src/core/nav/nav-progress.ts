/**
 * The navigation layer's bookkeeping: answering a path request for an agent's current goal
 * (snapping an off-mesh goal to the nearest reachable point, or failing it as unreachable),
 * and after each step, arrival (including arrival at an occupied goal), the no-progress
 * rule, and starting a side-step when an agent stalls (deadlock resolution).
 */
import type { Diagnostic } from '../diagnostics/index.ts';
import { NAV_ARRIVED, NAV_MOVING, NAV_WAITING, measureRemaining, type NavAgents } from './nav-agents.ts';
import type { Navigator } from './navigator.ts';
import type { PathQueue } from './path-queue.ts';
import type { SpatialGrid } from './spatial-grid.ts';

/** Options of arrival, progress and deadlock rules. */
export interface ProgressConfig {
  /** A goal off the navmesh moves to the nearest reachable point within this distance, metres; farther, it fails. */
  readonly goalSearchRadius: number;
  /** No progress for this long: replan once, then fail, seconds. */
  readonly stuckTimeS: number;
  /** Progress means getting this much closer along the path, metres. */
  readonly progressEpsilon: number;
  /** Slower than this fraction of the asked speed counts as stalled. */
  readonly stallSpeedFraction: number;
  /** Stalled this long: side-step (deadlock resolution), seconds. */
  readonly deadlockTimeS: number;
  /** How long a side-step lasts, seconds. */
  readonly sidestepTimeS: number;
  /** An agent stalled within this distance of its goal, touching an arrived agent nearer the goal, has arrived, metres. */
  readonly crowdedArrivalRadius: number;
  /** Stalled this long before crowded arrival counts (and arrived agents in the way step aside), seconds. */
  readonly crowdedArrivalTimeS: number;
  /** How long an arrived agent steps aside for a stalled one, seconds. */
  readonly yieldTimeS: number;
  /** While other agents are in the way, the no-progress clock runs at this fraction of time (waiting in a queue is not being stuck). */
  readonly crowdStuckRate: number;
}

/** What the layer shares with these rules. */
export interface NavLayerContext {
  readonly a: NavAgents;
  readonly cfg: ProgressConfig;
  readonly nav: Navigator;
  readonly goalLists: readonly (readonly (readonly number[])[])[];
  readonly cornerViews: readonly Float64Array[];
  readonly flagViews: readonly Uint8Array[];
  readonly queue: PathQueue;
  /** The clock of the step in progress. */
  clock: { readonly dt: number; readonly frame: number; readonly time: number };
  emit(type: 'goal-reached' | 'arrived' | 'goal-moved' | 'failed', i: number, d?: Diagnostic): void;
  fail(i: number, code: 'nav/goal-unreachable' | 'nav/stuck', message: string): void;
  startGoal(i: number, goalIndex: number): void;
  /** Scratch: 3 floats each. */
  readonly start: Float64Array;
  readonly snapped: Float64Array;
  readonly goalMoved: (i: number, distance: number) => Diagnostic;
}

/** Answers agent i's path request for its current goal. Allocates: no (but the navigator's query may). */
export function serveGoalPath(ctx: NavLayerContext, i: number): void {
  const { a, nav, cfg } = ctx;
  if (a.status[i] !== NAV_WAITING && a.status[i] !== NAV_MOVING) return;
  const target = ctx.goalLists[i][a.goalIndex[i]];
  if (!target) return;
  const first = a.status[i] === NAV_WAITING;
  ctx.start[0] = a.pos[3 * i]; ctx.start[1] = a.pos[3 * i + 1]; ctx.start[2] = a.pos[3 * i + 2];
  const corners = ctx.cornerViews[i];
  let r = nav.findPath(ctx.start, target, corners, ctx.flagViews[i]);
  if (!r.ok || r.nCorners === 0) {
    if (nav.nearestPoint(target, cfg.goalSearchRadius, ctx.snapped)) r = nav.findPath(ctx.start, ctx.snapped, corners, ctx.flagViews[i]);
    if (!r.ok || r.nCorners === 0) {
      ctx.fail(i, 'nav/goal-unreachable', `no walkable point within ${cfg.goalSearchRadius} m of goal [${target.join(', ')}]`);
      return;
    }
  }
  const n = r.nCorners;
  const e = 3 * (n - 1);
  const dx = corners[e] - target[0], dz = corners[e + 2] - target[2];
  const off = Math.sqrt(dx * dx + dz * dz);
  if (off > cfg.goalSearchRadius) {
    ctx.fail(i, 'nav/goal-unreachable', `goal [${target.join(', ')}] cannot be reached; the nearest reachable point is ${off.toFixed(2)} m away`);
    return;
  }
  if (first && off > Math.max(0.1, a.stopRadius[i])) ctx.emit('goal-moved', i, ctx.goalMoved(i, off));
  a.goal[3 * i] = corners[e]; a.goal[3 * i + 1] = corners[e + 1]; a.goal[3 * i + 2] = corners[e + 2];
  const base = a.maxCorners * i;
  a.restLength[base + n - 1] = 0;
  for (let k = n - 2; k >= 0; k--) {
    const o = 3 * k;
    const lx = corners[o + 3] - corners[o], ly = corners[o + 4] - corners[o + 1], lz = corners[o + 5] - corners[o + 2];
    a.restLength[base + k] = a.restLength[base + k + 1] + Math.sqrt(lx * lx + ly * ly + lz * lz);
  }
  a.nCorners[i] = n;
  a.cursor[i] = n > 1 ? 1 : 0;
  a.status[i] = NAV_MOVING;
  measureRemaining(a, i);
  a.bestRemaining[i] = a.remaining[i];
  a.progressTime[i] = ctx.clock.time;
}

/** True when an arrived agent touching i is nearer i's goal than i is. Allocates: no (no double crosses the call). */
function blockedByArrived(a: NavAgents, i: number, grid: SpatialGrid, near: Int32Array): boolean {
  const ex = a.goal[3 * i] - a.pos[3 * i], ez = a.goal[3 * i + 2] - a.pos[3 * i + 2];
  const dGoal2 = ex * ex + ez * ez;
  const nn = grid.queryAround(i, near);
  for (let k = 0; k < nn; k++) {
    const j = near[k];
    if (j === i || a.status[j] !== NAV_ARRIVED) continue;
    const dx = a.pos[3 * j] - a.pos[3 * i], dz = a.pos[3 * j + 2] - a.pos[3 * i + 2];
    const touch = a.radius[i] + a.radius[j] + 0.25;
    if (dx * dx + dz * dz > touch * touch) continue;
    const gx = a.goal[3 * i] - a.pos[3 * j], gz = a.goal[3 * i + 2] - a.pos[3 * j + 2];
    if (gx * gx + gz * gz < dGoal2) return true;
  }
  return false;
}

/** +1 (right) or -1 (left): away from the nearest agent ahead of i; right when none is to one side. */
function sidestepSide(a: NavAgents, i: number, grid: SpatialGrid, near: Int32Array): number {
  const px = a.pos[3 * i], pz = a.pos[3 * i + 2];
  let fx = a.pref[3 * i], fz = a.pref[3 * i + 2];
  const f = Math.sqrt(fx * fx + fz * fz);
  if (f < 1e-6) return 1;
  fx /= f; fz /= f;
  let best = Infinity, side = 1;
  const nn = grid.queryAround(i, near);
  for (let k = 0; k < nn; k++) {
    const j = near[k];
    if (j === i) continue;
    const ox = a.pos[3 * j] - px, oz = a.pos[3 * j + 2] - pz;
    const along = ox * fx + oz * fz;
    if (along <= 0) continue;
    const d2 = ox * ox + oz * oz;
    if (d2 < best) {
      best = d2;
      const lat = -ox * fz + oz * fx; // along the right vector (-fz, fx)
      side = lat > 0.1 ? -1 : 1;
    }
  }
  return side;
}

/** The nearest agent touching i ahead of it (along its asked velocity), or -1. Allocates: no. */
function agentAhead(a: NavAgents, i: number, grid: SpatialGrid, near: Int32Array): number {
  const fx = a.pref[3 * i], fz = a.pref[3 * i + 2];
  const px = a.pos[3 * i], pz = a.pos[3 * i + 2];
  let best = -1, bestD2 = Infinity;
  const nn = grid.queryAround(i, near);
  for (let k = 0; k < nn; k++) {
    const j = near[k];
    if (j === i) continue;
    const ox = a.pos[3 * j] - px, oz = a.pos[3 * j + 2] - pz;
    if (ox * fx + oz * fz <= 0) continue;
    const touch = a.radius[i] + a.radius[j] + 0.3;
    const d2 = ox * ox + oz * oz;
    if (d2 < touch * touch && d2 < bestD2) { bestD2 = d2; best = j; }
  }
  return best;
}

/** Arrived agent j steps aside, across i's way, to the side it already leans to. Allocates: no. */
function makeRoom(a: NavAgents, i: number, j: number, cfg: ProgressConfig): void {
  let fx = a.pref[3 * i], fz = a.pref[3 * i + 2];
  const f = Math.sqrt(fx * fx + fz * fz);
  if (f < 1e-6) return;
  fx /= f; fz /= f;
  const lat = (a.pos[3 * j] - a.pos[3 * i]) * -fz + (a.pos[3 * j + 2] - a.pos[3 * i + 2]) * fx;
  const side = lat < 0 ? -1 : 1;
  a.yieldDir[3 * j] = -fz * side; a.yieldDir[3 * j + 1] = 0; a.yieldDir[3 * j + 2] = fx * side;
  a.sidestepTime[j] = cfg.yieldTimeS;
}

/** Arrival, progress and deadlock rules after a step. Allocates: no (events aside). */
export function updateArrivalAndProgress(ctx: NavLayerContext, grid: SpatialGrid, near: Int32Array): void {
  const { a, cfg, clock } = ctx;
  const dt = clock.dt;
  for (let i = 0; i < a.n; i++) {
    if (a.active[i] === 0 || (a.status[i] !== NAV_MOVING && a.status[i] !== NAV_WAITING)) continue;
    const o = 3 * i;
    const gx = a.goal[o] - a.pos[o], gz = a.goal[o + 2] - a.pos[o + 2], gy = a.goal[o + 1] - a.pos[o + 1];
    const dGoal = Math.sqrt(gx * gx + gz * gz);
    const v = Math.sqrt(a.vel[o] * a.vel[o] + a.vel[o + 2] * a.vel[o + 2]);
    const p = Math.sqrt(a.pref[o] * a.pref[o] + a.pref[o + 2] * a.pref[o + 2]);
    if (p > 0.05 && v < cfg.stallSpeedFraction * p) a.stallTime[i] += dt; else a.stallTime[i] = 0;
    const sameFloor = (gy < 0 ? -gy : gy) < a.height[i];
    let reached = a.status[i] === NAV_MOVING && sameFloor && dGoal <= a.stopRadius[i];
    if (!reached && a.status[i] === NAV_MOVING && sameFloor && a.stallTime[i] >= cfg.crowdedArrivalTimeS && dGoal <= cfg.crowdedArrivalRadius) {
      reached = blockedByArrived(a, i, grid, near);
    }
    if (reached) {
      const gi = a.goalIndex[i];
      ctx.emit('goal-reached', i);
      if (gi + 1 >= ctx.goalLists[i].length) {
        a.status[i] = NAV_ARRIVED;
        a.arrivedAt[i] = clock.time;
        a.nCorners[i] = 0;
        a.sidestepTime[i] = 0;
        a.goal[o] = a.pos[o]; a.goal[o + 1] = a.pos[o + 1]; a.goal[o + 2] = a.pos[o + 2];
        ctx.emit('arrived', i);
      } else {
        ctx.startGoal(i, gi + 1);
      }
      continue;
    }
    if (a.status[i] !== NAV_MOVING) continue;
    const inTheWay = agentAhead(a, i, grid, near);
    if (inTheWay >= 0) {
      a.progressTime[i] += dt * (1 - cfg.crowdStuckRate);
      if (a.stallTime[i] >= cfg.crowdedArrivalTimeS && a.status[inTheWay] === NAV_ARRIVED && a.sidestepTime[inTheWay] <= 0) makeRoom(a, i, inTheWay, cfg);
    }
    measureRemaining(a, i);
    const rem = a.remaining[i];
    if (rem < a.bestRemaining[i] - cfg.progressEpsilon) {
      a.bestRemaining[i] = rem;
      a.progressTime[i] = clock.time;
    } else if (clock.time - a.progressTime[i] > cfg.stuckTimeS) {
      if (a.replans[i] === 0) {
        a.replans[i] = 1;
        a.progressTime[i] = clock.time;
        a.bestRemaining[i] = rem;
        ctx.queue.request(i, clock.frame);
      } else {
        ctx.fail(i, 'nav/stuck', `no progress toward goal ${a.goalIndex[i]} for ${cfg.stuckTimeS} s after a replan`);
        continue;
      }
    }
    if (a.stallTime[i] >= cfg.deadlockTimeS && a.sidestepTime[i] <= 0) {
      a.sidestepTime[i] = cfg.sidestepTimeS;
      a.sidestepSign[i] = sidestepSide(a, i, grid, near);
      a.stallTime[i] = 0;
    }
  }
}
