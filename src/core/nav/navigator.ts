/**
 * The Navigator contract (DESIGN.md section 6): what any navigation implementation offers the
 * navigation layer. Core has its own small value types here and imports no navigation
 * library; the recast-navigation-js implementation lives in src/nav-recast and the simple one
 * (straight lines with local separation) in simple-navigator.ts.
 *
 * Agents are small integer handles. Per-frame calls read and write typed arrays at an offset
 * (3 floats, x y z) so that no double is boxed and nothing is allocated; they say so.
 */
import type { Diagnostic } from '../diagnostics/index.ts';
import type { NavBoxDef, NavBuildParams, NavCrowdDef, NavGroundDef, NavOffMeshLinkDef } from './nav-schema.ts';

/** Walkable triangles: positions (3 per vertex) and indices (3 per triangle). */
export interface NavTriangles {
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
}

/** Everything a navigator builds from. */
export interface NavBuildInput {
  /** Walkable geometry: the ground and the meshes (box obstacles are apart, below). */
  readonly triangles: NavTriangles;
  /** The walkable ground rectangle, when the scene has one. */
  readonly ground?: NavGroundDef;
  /** Static box obstacles. */
  readonly boxes: readonly NavBoxDef[];
  readonly offMeshLinks: readonly NavOffMeshLinkDef[];
  readonly params: NavBuildParams;
  readonly crowd: NavCrowdDef;
  /** Most agents the crowd holds. */
  readonly maxAgents: number;
  /** Largest agent radius the crowd must hold, metres. */
  readonly maxAgentRadius: number;
  /** A stored navmesh (the implementation's own export); when it loads, nothing is built. */
  readonly stored?: Uint8Array;
  /**
   * Called as the build goes, with the fraction done (0 to 1) and a stage name ('checked',
   * 'tiles', 'obstacles', 'done'); tiled builds report every tile.
   */
  readonly onProgress?: (fraction: number, stage: string) => void;
}

/** What a finished build reports. */
export interface NavBuildStats {
  /** Wall-clock build time, ms (0 when a stored navmesh was loaded). */
  readonly buildMs: number;
  readonly tiles: number;
  readonly polys: number;
  /** True when the navmesh came from the stored export. */
  readonly fromStored: boolean;
}

/** The result of a build: on failure the previous navmesh (if any) keeps working. */
export type NavBuildResult =
  | { readonly ok: true; readonly stats: NavBuildStats; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** A navigation agent's physical parameters. */
export interface NavAgentParams {
  /** Metres. */
  readonly radius: number;
  /** Metres. */
  readonly height: number;
  /** m/s. */
  readonly maxSpeed: number;
  /** m/s^2. */
  readonly maxAcceleration: number;
}

/** The result of a path query. */
export interface NavPathResult {
  /** False when no path exists at all (start or end not on the navmesh). */
  readonly ok: boolean;
  /** True when the path stops short of the end (the end is not reachable from the start). */
  readonly partial: boolean;
  /** Number of corners written (start and end included). */
  readonly nCorners: number;
  /** Length of the polyline, metres. */
  readonly length: number;
}

/** The result of adding or moving an obstacle. */
export type NavObstacleResult = { readonly ok: true; readonly id: number } | { readonly ok: false; readonly diagnostic: Diagnostic };

/** Debug geometry of the navmesh (for overlays): triangles in world space. */
export interface NavDebugMesh {
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
}

/** Corner flag: the path takes an off-mesh link from this corner to the next (Detour's value). */
export const NAV_CORNER_OFFMESH = 4;

/** A navigation implementation. Whatever holds WASM memory is freed by destroy(). */
export interface Navigator {
  /** 'recast', 'simple', ... */
  readonly kind: string;
  /** True once a build (or a stored navmesh) succeeded. */
  readonly isReady: boolean;
  /**
   * Builds the navmesh and the crowd from the input. A failed build returns diagnostics and
   * leaves the previous navmesh, crowd and agents as they were. A successful rebuild re-adds
   * the existing agents at their positions. Allocates: yes.
   */
  build(input: NavBuildInput): NavBuildResult;
  /** Adds an agent at `position` (snapped to the navmesh); returns its handle, or -1 when full or off the navmesh. */
  addAgent(position: ArrayLike<number>, params: NavAgentParams): number;
  removeAgent(agent: number): void;
  /** Changes an agent's parameters. */
  setAgentParams(agent: number, params: NavAgentParams): void;
  /**
   * Turns the agent's avoidance of other agents on or off (Detour's obstacle avoidance; the
   * simple navigator's separation). Off, it moves at its requested velocity, kept on the
   * navmesh; the navigation layer does this while it resolves a deadlock. Allocates: no.
   */
  setAvoidance(agent: number, enabled: boolean): void;
  /**
   * The velocity the agent wants this step (3 floats at v[offset]); the navigator avoids
   * other agents and obstacles, limits acceleration and keeps the agent on the navmesh.
   * Allocates: no.
   */
  requestVelocity(agent: number, v: Float64Array, offset: number): void;
  /**
   * Lets the implementation plan and follow a path to `target` by itself (the library's own
   * path following; the navigation layer uses requestVelocity instead). Returns false when
   * the target is not on the navmesh.
   */
  requestTarget(agent: number, target: ArrayLike<number>): boolean;
  /** Advances every agent by clock.dt seconds. */
  step(clock: { readonly dt: number }): void;
  /** Writes the agent's position into out[offset..offset+3]. Allocates: no. */
  readPosition(agent: number, out: Float64Array, offset: number): void;
  /** Writes the agent's velocity into out[offset..offset+3]. Allocates: no. */
  readVelocity(agent: number, out: Float64Array, offset: number): void;
  /**
   * Moves the agent a short way to p[offset..], sliding along the walkable surface from where
   * it is, and keeps its velocity and state (used to resolve overlaps). Writes where it ended
   * up back into p. Allocates: no.
   */
  nudgeAgent(agent: number, p: Float64Array, offset: number): void;
  /** Puts the agent at `position` (snapped to the navmesh) with zero velocity. */
  teleportAgent(agent: number, position: ArrayLike<number>): void;
  /**
   * The shortest path from start to end along the navmesh: writes up to out.length / 3
   * corners (x y z each) into out, and into outFlags (when given) each corner's flags
   * ({@link NAV_CORNER_OFFMESH}). Start and end are snapped onto the navmesh first.
   */
  findPath(start: ArrayLike<number>, end: ArrayLike<number>, out: Float64Array, outFlags?: Uint8Array): NavPathResult;
  /**
   * The nearest walkable point to p within `searchRadius` metres horizontally (and a few
   * metres vertically); writes it into out and returns true, or returns false.
   */
  nearestPoint(p: ArrayLike<number>, searchRadius: number, out: Float64Array): boolean;
  /**
   * True when the straight line from a[ao] to b[bo] (3 floats each) stays on the walkable
   * surface (a navmesh raycast). Allocates: no.
   */
  isWalkableLine(a: Float64Array, ao: number, b: Float64Array, bo: number): boolean;
  /** Adds a box obstacle while the scene runs (tile cache). */
  addObstacle(box: NavBoxDef): NavObstacleResult;
  /** Moves an obstacle: it is removed and added again; its id may change. */
  moveObstacle(id: number, box: NavBoxDef): NavObstacleResult;
  removeObstacle(id: number): boolean;
  /** True while obstacle changes are still being applied to the navmesh. */
  readonly obstaclesPending: boolean;
  /** The navmesh in the implementation's own binary format (to store in the scene), or undefined. */
  exportNavMesh(): Uint8Array | undefined;
  /** The navmesh's triangles, for debug overlays. */
  debugMesh(): NavDebugMesh;
  /** Objects over native memory this navigator holds now (0 after destroy). */
  liveObjects(): number;
  destroy(): void;
}

/** Makes a navigator of one kind. */
export type NavigatorFactory = () => Navigator;
