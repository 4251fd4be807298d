/**
 * The navigation layer's agent state, struct of arrays, sized once for `capacity` agents.
 * Vectors are 3 floats per agent (x y z) at 3 * i; paths are `maxCorners` corners per agent
 * at 3 * maxCorners * i, with `restLength` (the path length from each corner to the end) and
 * corner flags beside them. The layer owns this; tests and the scenario runner read it.
 */

/** An agent's phase. */
export const NAV_IDLE = 0, NAV_WAITING = 1, NAV_MOVING = 2, NAV_ARRIVED = 3, NAV_FAILED = 4, NAV_LINK = 5;

/** Names of the phases, by value. */
export const NAV_STATUS_NAMES = ['idle', 'waiting', 'moving', 'arrived', 'failed', 'link'] as const;
/** A phase name. */
export type NavStatusName = (typeof NAV_STATUS_NAMES)[number];

/** The state arrays. */
export interface NavAgents {
  readonly capacity: number;
  readonly maxCorners: number;
  /** Agents in use: 0..n-1. */
  n: number;
  /** The navigator's handle per agent. */
  readonly handle: Int32Array;
  readonly status: Uint8Array;
  /** 3 per agent: position and velocity as the navigator reports them (after overlap resolution). */
  readonly pos: Float64Array;
  readonly vel: Float64Array;
  /** 3 per agent: the velocity asked of the navigator this frame. */
  readonly pref: Float64Array;
  readonly radius: Float64Array;
  readonly height: Float64Array;
  readonly maxSpeed: Float64Array;
  readonly maxAccel: Float64Array;
  readonly stopRadius: Float64Array;
  readonly arriveRadius: Float64Array;
  /** 3 per agent: the goal being walked to (snapped onto the navmesh); once arrived, the spot it holds. */
  readonly goal: Float64Array;
  /** Index of the current goal in the agent's goal list. */
  readonly goalIndex: Int32Array;
  /** 3 * maxCorners per agent. */
  readonly corners: Float64Array;
  /** maxCorners per agent: path length from corner k to the path's end. */
  readonly restLength: Float64Array;
  /** maxCorners per agent: corner flags (NAV_CORNER_OFFMESH). */
  readonly cornerFlags: Uint8Array;
  readonly nCorners: Int32Array;
  /** Index of the corner being walked to. */
  readonly cursor: Int32Array;
  /** Distance left along the path (measureRemaining writes it). */
  readonly remaining: Float64Array;
  /** Shortest remaining distance to the goal seen, and when (s), for the no-progress rule. */
  readonly bestRemaining: Float64Array;
  readonly progressTime: Float64Array;
  /** Seconds the agent has been slower than a fraction of its speed while it should move. */
  readonly stallTime: Float64Array;
  /** Seconds of side-stepping left (deadlock resolution) and its side: +1 right, -1 left. */
  readonly sidestepTime: Float64Array;
  readonly sidestepSign: Float64Array;
  /** Replans made for the current goal because of no progress. */
  readonly replans: Uint8Array;
  /** Simulated time the last goal was reached (s), or -1. */
  readonly arrivedAt: Float64Array;
  /** Off-mesh link traversal: 3 start, 3 end, and progress in [0, 1]. */
  readonly linkFrom: Float64Array;
  readonly linkTo: Float64Array;
  readonly linkT: Float64Array;
  /** 3 per agent: the direction an arrived agent steps aside to make room (while sidestepTime > 0). */
  readonly yieldDir: Float64Array;
  /** 1 while the navigator's avoidance is off for the agent (during a deadlock side-step). */
  readonly avoidanceOff: Uint8Array;
  /** Overlap pass: 1 when the agent was moved this frame. */
  readonly moved: Uint8Array;
  /** 1 for agents in use (not removed). */
  readonly active: Uint8Array;
}

/** Allocates the state for `capacity` agents with paths of up to `maxCorners` corners. */
export function createNavAgents(capacity: number, maxCorners: number): NavAgents {
  const c = Math.max(1, capacity);
  const f = (k: number): Float64Array => new Float64Array(k * c);
  return {
    capacity: c, maxCorners, n: 0,
    handle: new Int32Array(c).fill(-1), status: new Uint8Array(c),
    pos: f(3), vel: f(3), pref: f(3),
    radius: f(1), height: f(1), maxSpeed: f(1), maxAccel: f(1), stopRadius: f(1), arriveRadius: f(1),
    goal: f(3), goalIndex: new Int32Array(c),
    corners: f(3 * maxCorners), restLength: f(maxCorners), cornerFlags: new Uint8Array(c * maxCorners),
    nCorners: new Int32Array(c), cursor: new Int32Array(c),
    remaining: f(1), bestRemaining: f(1), progressTime: f(1), stallTime: f(1), sidestepTime: f(1), sidestepSign: f(1),
    replans: new Uint8Array(c), arrivedAt: f(1).fill(-1),
    linkFrom: f(3), linkTo: f(3), linkT: f(1),
    yieldDir: f(3), avoidanceOff: new Uint8Array(c),
    moved: new Uint8Array(c), active: new Uint8Array(c),
  };
}

/**
 * Distance left along agent i's path (to the current corner, then along the rest), written
 * into a.remaining[i]: no double crosses the call. Allocates: no.
 */
export function measureRemaining(a: NavAgents, i: number): void {
  const n = a.nCorners[i];
  if (n === 0) {
    const dx = a.goal[3 * i] - a.pos[3 * i], dz = a.goal[3 * i + 2] - a.pos[3 * i + 2];
    a.remaining[i] = Math.sqrt(dx * dx + dz * dz);
    return;
  }
  const k = a.cursor[i] < n ? a.cursor[i] : n - 1;
  const o = 3 * (a.maxCorners * i + k);
  const dx = a.corners[o] - a.pos[3 * i], dz = a.corners[o + 2] - a.pos[3 * i + 2];
  a.remaining[i] = Math.sqrt(dx * dx + dz * dz) + a.restLength[a.maxCorners * i + k];
}
