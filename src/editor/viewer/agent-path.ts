/**
 * What the paths overlay reads of a navigation agent (the navigation layer's struct-of-arrays
 * state, src/core/nav/nav-agents.ts): the path still ahead (the agent's position, then the
 * corners from the one it walks to up to the path's end) and its target (the goal being
 * walked to), while it walks. Pure: runs in Node; nothing here allocates.
 */
import { NAV_LINK, NAV_MOVING, NAV_WAITING, type NavAgents } from '../../core/nav/index.ts';

/** True while agent i walks toward a goal (waiting for its path, moving, or on an off-mesh link). */
export function isWalking(agents: NavAgents, i: number): boolean {
  const s = agents.status[i];
  return agents.active[i] === 1 && (s === NAV_MOVING || s === NAV_WAITING || s === NAV_LINK);
}

/**
 * Writes agent i's path ahead into out[o..]: its position, then its corners from the cursor
 * on (3 floats each); returns the number of points (0 when it is not walking). `out` needs
 * 3 * (maxCorners + 1) floats from o. Allocates: no.
 */
export function agentPathPoints(agents: NavAgents, i: number, out: Float32Array, o = 0): number {
  if (!isWalking(agents, i) || agents.nCorners[i] === 0) return 0;
  out[o] = agents.pos[3 * i]; out[o + 1] = agents.pos[3 * i + 1]; out[o + 2] = agents.pos[3 * i + 2];
  let n = 1;
  const base = 3 * agents.maxCorners * i;
  for (let k = agents.cursor[i] < 0 ? 0 : agents.cursor[i]; k < agents.nCorners[i]; k++, n++) {
    out[o + 3 * n] = agents.corners[base + 3 * k];
    out[o + 3 * n + 1] = agents.corners[base + 3 * k + 1];
    out[o + 3 * n + 2] = agents.corners[base + 3 * k + 2];
  }
  return n;
}

/** Writes agent i's target (its current goal) into out[o..o+3]; false when it is not walking. Allocates: no. */
export function agentTarget(agents: NavAgents, i: number, out: Float32Array, o = 0): boolean {
  if (!isWalking(agents, i)) return false;
  out[o] = agents.goal[3 * i]; out[o + 1] = agents.goal[3 * i + 1]; out[o + 2] = agents.goal[3 * i + 2];
  return true;
}
