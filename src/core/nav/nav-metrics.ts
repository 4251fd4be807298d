/**
 * SteerBench-style metrics of a navigation run (Singh et al., "SteerBench", 2009, and the
 * principle-of-least-effort energy of Guy et al., 2010), sampled after every step:
 *   - agentCollisions: pairs of agents closer than the sum of their radii (with a 1% tolerance
 *     for the overlap pass's rounding), counted once per new contact;
 *   - obstacleCollisions: an agent closer to a box obstacle's footprint than its radius
 *     (same tolerance), once per new contact;
 *   - meanTimeToGoalS: mean over arrived agents of the time their last goal was reached;
 *   - meanPathRatio: over arrived agents, the length travelled over the navmesh's shortest
 *     path from the start through every goal;
 *   - energy: mean over agents of the integral of e_s + e_w |v|^2 (e_s = 2.23 J/(kg s),
 *     e_w = 1.26 J s/(kg m^2)) until the agent arrived, in J/kg;
 *   - maxOverlap: the largest overlap seen, as a fraction of the pair's sum of radii.
 */
import { BOX_STRIDE, boxFootprintDistance, compileBoxes } from './boxes.ts';
import { NAV_ARRIVED, NAV_FAILED, type NavAgents } from './nav-agents.ts';
import type { NavLayer } from './nav-layer.ts';
import type { NavBoxDef } from './nav-schema.ts';
import { createSpatialGrid } from './spatial-grid.ts';

/** The metrics, as `npm run scenario -- --json` prints them (plus a few extra fields). */
export interface NavMetrics {
  readonly agents: number;
  readonly arrived: number;
  readonly simSeconds: number;
  readonly agentCollisions: number;
  readonly obstacleCollisions: number;
  readonly meanTimeToGoalS: number;
  readonly meanPathRatio: number;
  readonly energy: number;
  readonly wallMsPerFrame: number;
  /** Extra: agents that failed (unreachable or stuck). */
  readonly failed: number;
  /** Extra: the largest overlap seen, fraction of the sum of radii. */
  readonly maxOverlap: number;
  /** Extra: the longest wait of a path request, frames. */
  readonly maxPathWaitFrames: number;
}

/** A recorder. */
export interface NavMetricsRecorder {
  /** Samples the layer after a step of dt seconds. */
  sample(dt: number): void;
  /** The metrics so far. */
  result(simSeconds: number, wallMs: number, frames: number): NavMetrics;
}

const E_S = 2.23, E_W = 1.26, TOLERANCE = 0.99;

/** Shortest navmesh length from the agent's start through each of its goals, metres. */
function shortestLength(layer: NavLayer, i: number, start: Float64Array): number {
  const buf = new Float64Array(3 * 256);
  let from: ArrayLike<number> = start;
  let total = 0;
  for (const g of layer.goals(i)) {
    const r = layer.navigator.findPath(from, g, buf);
    if (!r.ok) return NaN;
    total += r.length;
    from = buf.slice(3 * (r.nCorners - 1), 3 * r.nCorners);
  }
  return total;
}

/** Starts recording `layer` (call before the first step); `boxes` are the obstacles to test. */
export function createNavMetrics(layer: NavLayer, boxes: readonly NavBoxDef[]): NavMetricsRecorder {
  const a: NavAgents = layer.agents;
  const n = a.n;
  const compiled = compileBoxes(boxes);
  const shortest = new Float64Array(n);
  for (let i = 0; i < n; i++) shortest[i] = shortestLength(layer, i, a.pos.slice(3 * i, 3 * i + 3));
  const travelled = new Float64Array(n);
  const energy = new Float64Array(n);
  const last = a.pos.slice(0, 3 * n);
  const grid = createSpatialGrid(n, 2 * Math.max(0.5, ...Array.from(a.radius.subarray(0, n))));
  const near = new Int32Array(256);
  let contacts = new Set<number>(), next = new Set<number>();
  let boxContacts = new Set<number>(), nextBox = new Set<number>();
  let agentCollisions = 0, obstacleCollisions = 0, maxOverlap = 0;
  return {
    sample(dt) {
      for (let i = 0; i < n; i++) {
        const dx = a.pos[3 * i] - last[3 * i], dz = a.pos[3 * i + 2] - last[3 * i + 2];
        if (a.status[i] !== NAV_ARRIVED || a.arrivedAt[i] < 0) {
          travelled[i] += Math.sqrt(dx * dx + dz * dz);
          const v2 = a.vel[3 * i] * a.vel[3 * i] + a.vel[3 * i + 2] * a.vel[3 * i + 2];
          energy[i] += (E_S + E_W * v2) * dt;
        }
        last[3 * i] = a.pos[3 * i]; last[3 * i + 1] = a.pos[3 * i + 1]; last[3 * i + 2] = a.pos[3 * i + 2];
      }
      grid.rebuild(a.pos, a.active, n);
      next.clear();
      for (let i = 0; i < n; i++) {
        const nn = grid.queryAround(i, near);
        for (let k = 0; k < nn; k++) {
          const j = near[k];
          if (j <= i) continue;
          const dy = a.pos[3 * i + 1] - a.pos[3 * j + 1];
          if (Math.abs(dy) > Math.max(a.height[i], a.height[j])) continue;
          const dx = a.pos[3 * i] - a.pos[3 * j], dz = a.pos[3 * i + 2] - a.pos[3 * j + 2];
          const sum = a.radius[i] + a.radius[j];
          const d = Math.sqrt(dx * dx + dz * dz);
          if (d >= sum * TOLERANCE) continue;
          const over = (sum - d) / sum;
          if (over > maxOverlap) maxOverlap = over;
          const key = i * n + j;
          next.add(key);
          if (!contacts.has(key)) agentCollisions++;
        }
      }
      [contacts, next] = [next, contacts];
      nextBox.clear();
      for (let b = 0; b < boxes.length; b++) {
        const o = BOX_STRIDE * b;
        for (let i = 0; i < n; i++) {
          const y = a.pos[3 * i + 1];
          if (y > compiled[o + 1] + compiled[o + 4] || y + a.height[i] < compiled[o + 1] - compiled[o + 4]) continue;
          if (boxFootprintDistance(compiled, o, a.pos[3 * i], a.pos[3 * i + 2]) >= a.radius[i] * TOLERANCE) continue;
          const key = b * n + i;
          nextBox.add(key);
          if (!boxContacts.has(key)) obstacleCollisions++;
        }
      }
      [boxContacts, nextBox] = [nextBox, boxContacts];
    },
    result(simSeconds, wallMs, frames) {
      let arrived = 0, failed = 0, tSum = 0, ratioSum = 0, ratioN = 0, eSum = 0;
      for (let i = 0; i < n; i++) {
        eSum += energy[i];
        if (a.status[i] === NAV_FAILED) failed++;
        if (a.status[i] !== NAV_ARRIVED || a.arrivedAt[i] < 0) continue;
        arrived++;
        tSum += a.arrivedAt[i];
        if (shortest[i] > 0) { ratioSum += travelled[i] / shortest[i]; ratioN++; }
      }
      return {
        agents: n, arrived, simSeconds, agentCollisions, obstacleCollisions,
        meanTimeToGoalS: arrived > 0 ? tSum / arrived : 0,
        meanPathRatio: ratioN > 0 ? ratioSum / ratioN : 0,
        energy: n > 0 ? eSum / n : 0,
        wallMsPerFrame: frames > 0 ? wallMs / frames : 0,
        failed, maxOverlap, maxPathWaitFrames: layer.maxPathWaitFrames,
      };
    },
  };
}
