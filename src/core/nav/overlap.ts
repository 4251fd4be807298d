/**
 * The final overlap-resolution pass: after the navigator has moved every agent, pairs closer
 * than the sum of their radii are pushed apart along the line between them (half each,
 * Gauss-Seidel, a few sweeps), and every agent that moved is put back through the
 * navigator, which slides it along the walkable surface so a push never leaves the navmesh.
 * Detour's own collision step looks at 6 neighbours at most; this pass looks at all of them,
 * so dense crowds keep the layer's bound (no overlap above 10% of the sum of radii).
 */
import { NAV_LINK, type NavAgents } from './nav-agents.ts';
import type { Navigator } from './navigator.ts';
import type { SpatialGrid } from './spatial-grid.ts';

/** Options of the overlap pass. */
export interface OverlapConfig {
  /** Sweeps over all pairs per round. */
  readonly sweeps: number;
  /** Rounds of (sweeps, then put the moved agents back on the navmesh). */
  readonly rounds: number;
  /** Pairs are separated to this fraction of the sum of radii (a little slack avoids jitter). */
  readonly target: number;
}

/** Defaults of {@link OverlapConfig}. */
export const overlapDefaults: OverlapConfig = { sweeps: 8, rounds: 3, target: 0.995 };

/** Scratch of the pass: neighbour candidates and two work lists of agents to revisit. */
export interface OverlapScratch {
  readonly near: Int32Array;
  listA: Int32Array;
  listB: Int32Array;
  /** 1 while the agent is on the list being built (no duplicates). */
  mark: Uint8Array;
  /** [0]: the largest overlap met in the last sweep of the last pass (a Float64Array, so no double is boxed). */
  readonly worst: Float64Array;
}

/** Makes the scratch for up to `capacity` agents (neighbour lists up to 128 candidates). */
export function createOverlapScratch(capacity = 1): OverlapScratch {
  const c = Math.max(1, capacity);
  return { near: new Int32Array(128), listA: new Int32Array(c), listB: new Int32Array(c), mark: new Uint8Array(c), worst: new Float64Array(1) };
}

/** The pass's running state between sweeps (module scratch; the pass is not re-entrant). */
const state = { worst: 0, nNext: 0 };

/**
 * Separates agent i from its neighbours (j > i only when `half`, for the first full sweep);
 * agents pushed are appended to s.listB. Writes a.pos, a.moved and state. Allocates: no.
 */
function separate(a: NavAgents, i: number, half: boolean, grid: SpatialGrid, s: OverlapScratch, cfg: OverlapConfig): void {
  const target = cfg.target;
  const pos = a.pos, near = s.near;
  const nn = grid.queryAround(i, near);
  for (let k = 0; k < nn; k++) {
    const j = near[k];
    if (j === i || (half && j < i) || a.status[j] === NAV_LINK) continue;
    const dy = pos[3 * i + 1] - pos[3 * j + 1];
    if (dy > a.height[i] || -dy > a.height[j]) continue; // different floors
    const dx = pos[3 * i] - pos[3 * j], dz = pos[3 * i + 2] - pos[3 * j + 2];
    const sum = a.radius[i] + a.radius[j];
    const d2 = dx * dx + dz * dz;
    const want = sum * target;
    if (d2 >= want * want) continue;
    const d = Math.sqrt(d2);
    const over = (sum - d) / sum;
    if (over > state.worst) state.worst = over;
    let nx = 1, nz = 0;
    if (d > 1e-9) { nx = dx / d; nz = dz / d; } else if (((i + j) & 1) === 1) { nx = 0; nz = 1; }
    const push = 0.5 * (want - d);
    pos[3 * i] += nx * push; pos[3 * i + 2] += nz * push;
    pos[3 * j] -= nx * push; pos[3 * j + 2] -= nz * push;
    a.moved[i] = 1;
    a.moved[j] = 1;
    if (s.mark[i] === 0) { s.mark[i] = 1; s.listB[state.nNext++] = i; }
    if (s.mark[j] === 0) { s.mark[j] = 1; s.listB[state.nNext++] = j; }
  }
}

/**
 * Resolves overlaps among the layer's agents (see the file header): a full sweep, then sweeps
 * over only the agents pushed in the sweep before, until no pair is closer than
 * `target` times its sum of radii or the sweeps run out; then the moved agents go back
 * through the navigator. Writes the largest overlap met in the last sweep, as a fraction of
 * the sum of radii, into scratch.worst[0]. Allocates: no.
 */
export function resolveOverlaps(a: NavAgents, nav: Navigator, grid: SpatialGrid, scratch: OverlapScratch, cfg: OverlapConfig): void {
  let worst = 0;
  a.moved.fill(0, 0, a.n);
  for (let round = 0; round < cfg.rounds; round++) {
    grid.rebuild(a.pos, a.active, a.n);
    let nList = -1; // -1: every agent
    for (let sweepIndex = 0; sweepIndex < cfg.sweeps && nList !== 0; sweepIndex++) {
      state.worst = 0;
      state.nNext = 0;
      if (nList < 0) {
        for (let i = 0; i < a.n; i++) if (a.active[i] === 1 && a.status[i] !== NAV_LINK) separate(a, i, true, grid, scratch, cfg);
      } else {
        for (let k = 0; k < nList; k++) separate(a, scratch.listA[k], false, grid, scratch, cfg);
      }
      worst = state.worst;
      nList = state.nNext;
      for (let k = 0; k < nList; k++) scratch.mark[scratch.listB[k]] = 0;
      const t = scratch.listA; scratch.listA = scratch.listB; scratch.listB = t;
    }
    if (worst === 0) break;
    for (let i = 0; i < a.n; i++) {
      if (a.moved[i] === 1 && a.active[i] === 1) nav.nudgeAgent(a.handle[i], a.pos, 3 * i);
    }
  }
  scratch.worst[0] = worst;
}
