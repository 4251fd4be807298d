/**
 * The recast-navigation-js Navigator: a Detour navmesh (solo, tiled or tile cache), a Detour
 * crowd for predictive avoidance with Recast's four avoidance quality presets, tile cache box
 * obstacles that change at run time, off-mesh links, and path and nearest-point queries.
 *
 * The navigation layer drives agents by velocity (requestVelocity), so Detour does
 * avoidance, acceleration limits and keeping agents on the mesh, while paths, arrival and
 * deadlock handling stay in the layer. Per-frame calls use the raw bindings with scratch
 * objects made once, so they allocate no JS objects. Call `await initRecast()` once before
 * creating one; destroy() frees every native object it made.
 */
import { NavMeshQuery, Raw, getNavMeshPositionsAndIndices, init, type NavMesh, type Obstacle, type RawModule, type TileCache, type TileCacheMeshProcess } from '@recast-navigation/core';
import { diagnostic } from '../core/diagnostics/index.ts';
import type { NavAgentParams, NavBoxDef, NavBuildInput, NavBuildResult, NavObstacleResult, NavPathResult, Navigator, NavigatorFactory } from '../core/nav/index.ts';
import { addTileCacheBox, buildRecastNavMesh, packStoredNavMesh } from './recast-build.ts';
import { createRecastScratch, type RecastScratch } from './recast-scratch.ts';

/** Detour crowd flags (DetourCrowd.h). */
const DT_CROWD_OBSTACLE_AVOIDANCE = 2, DT_CROWD_SEPARATION = 4;
/** Recast demo's avoidance presets: adaptive divisions, rings, depth. */
const AVOIDANCE_PRESETS = { low: [5, 2, 1], medium: [5, 2, 2], good: [7, 2, 3], high: [7, 3, 3] } as const;

/** Options of the recast navigator. */
export interface RecastNavigatorConfig {
  /** Detour's separation weight (0 turns separation off). */
  readonly separationWeight: number;
  /** Neighbour and wall query range as a multiple of the agent radius. */
  readonly collisionQueryRangeRadii: number;
  /** Search box for snapping points onto the navmesh: vertical half-height, metres. */
  readonly snapHalfHeight: number;
}

/** Defaults of {@link RecastNavigatorConfig}. */
export const recastNavigatorDefaults: RecastNavigatorConfig = { separationWeight: 0, collisionQueryRangeRadii: 8, snapHalfHeight: 2 };

let initDone: Promise<void> | undefined;
/** Loads the recast WASM module once (safe to call again). */
export function initRecast(): Promise<void> {
  initDone ??= init();
  return initDone;
}

let liveTotal = 0;
/** Native objects held by every recast navigator in this process (0 when all are destroyed). */
export function recastLiveObjects(): number {
  return liveTotal;
}

interface AgentRecord { params: NavAgentParams; active: boolean }

/** The WASM heap as float32 (re-read on every use: growing the memory replaces the view). */
const heapModule = (): { HEAPF32: Float32Array } => Raw.Module as unknown as { HEAPF32: Float32Array };

/**
 * Where dtCrowdAgent keeps npos and vel, in floats from the start of the struct, found once by
 * writing marker values through the bindings and looking for them in the heap. Per-frame
 * reads then index the heap directly instead of calling one binding per component (each such
 * call returns a double that V8 may box). -1 when the probe fails (the bindings are used).
 */
let agentLayout: { npos: number; vel: number } | undefined;
function probeAgentLayout(agent: RawModule.dtCrowdAgent): { npos: number; vel: number } {
  if (agentLayout) return agentLayout;
  const base = Raw.Module.getPointer(agent) >> 2;
  const find = (get: (k: number) => number, set: (k: number, v: number) => void, marks: number[]): number => {
    const saved = [get(0), get(1), get(2)];
    marks.forEach((m, k) => set(k, m));
    const h = heapModule().HEAPF32;
    let at = -1;
    for (let j = 0; j < 2048 && at < 0; j++) if (h[base + j] === marks[0] && h[base + j + 1] === marks[1] && h[base + j + 2] === marks[2]) at = j;
    saved.forEach((v, k) => set(k, v));
    return at;
  };
  agentLayout = {
    npos: find((k) => agent.get_npos(k), (k, v) => agent.set_npos(k, v), [1234.5, -2345.25, 3456.75]),
    vel: find((k) => agent.get_vel(k), (k, v) => agent.set_vel(k, v), [-4321.5, 5432.25, -6543.75]),
  };
  return agentLayout;
}

/** Makes a recast navigator. `initRecast()` must have finished. */
export function createRecastNavigator(config: Partial<RecastNavigatorConfig> = {}): Navigator {
  if (!Raw.Module) throw new Error('[nav-recast] call await initRecast() before createRecastNavigator()');
  const cfg = { ...recastNavigatorDefaults, ...config };
  let navMesh: NavMesh | undefined;
  let tileCache: TileCache | undefined;
  let meshProcess: TileCacheMeshProcess | undefined;
  let query: NavMeshQuery | undefined;
  let crowd: RawModule.dtCrowd | undefined;
  let agentsRaw: RawModule.dtCrowdAgent[] = [];
  // Per agent: the float index of its npos and vel in the WASM heap (-1: use the bindings).
  const nposAt: number[] = [], velAt: number[] = [];
  const locate = (idx: number): void => {
    const raw = agentsRaw[idx];
    const layout = probeAgentLayout(raw);
    const base = Raw.Module.getPointer(raw) >> 2;
    nposAt[idx] = layout.npos >= 0 ? base + layout.npos : -1;
    velAt[idx] = layout.vel >= 0 ? base + layout.vel : -1;
  };
  const agents: AgentRecord[] = [];
  let lastInput: NavBuildInput | undefined;
  let pending = false;
  const obstacles = new Map<number, Obstacle>(); // our id -> tile cache obstacle
  let nextObstacleId = 1;
  // The ground rectangle for snapping heights: [y, cell height, x0, x1, z0, z1] (none: empty range).
  const groundLevel = Float64Array.of(0, 0, 1, -1, 1, -1);
  let scratch: RecastScratch | undefined = createRecastScratch();
  let live = 1;
  liveTotal += 1;
  const s = (): RecastScratch => scratch ?? (() => { throw new Error('[nav-recast] navigator used after destroy()'); })();

  const track = (n: number): void => { live += n; liveTotal += n; };

  const agentParamsRaw = (p: NavAgentParams): RawModule.dtCrowdAgentParams => {
    const raw = new Raw.Module.dtCrowdAgentParams();
    raw.radius = p.radius;
    raw.height = p.height;
    raw.maxAcceleration = p.maxAcceleration;
    raw.maxSpeed = p.maxSpeed;
    raw.collisionQueryRange = p.radius * cfg.collisionQueryRangeRadii;
    raw.pathOptimizationRange = p.radius * 30;
    raw.separationWeight = cfg.separationWeight;
    raw.updateFlags = DT_CROWD_OBSTACLE_AVOIDANCE | (cfg.separationWeight > 0 ? DT_CROWD_SEPARATION : 0);
    raw.obstacleAvoidanceType = 0;
    raw.queryFilterType = 0;
    return raw;
  };

  const makeCrowd = (mesh: NavMesh, input: NavBuildInput): RawModule.dtCrowd => {
    const c = Raw.Detour.allocCrowd();
    c.init(Math.max(1, input.maxAgents), Math.max(0.1, input.maxAgentRadius), mesh.raw.getNavMesh());
    const [divs, rings, depth] = AVOIDANCE_PRESETS[input.crowd.avoidanceQuality];
    const oa = new Raw.Module.dtObstacleAvoidanceParams();
    oa.velBias = 0.5; oa.weightDesVel = 2; oa.weightCurVel = 0.75; oa.weightSide = 0.75; oa.weightToi = 2.5;
    oa.horizTime = 2.5; oa.gridSize = 33; oa.adaptiveDivs = divs; oa.adaptiveRings = rings; oa.adaptiveDepth = depth;
    c.setObstacleAvoidanceParams(0, oa);
    Raw.destroy(oa);
    return c;
  };

  const freeWorld = (): void => {
    if (crowd) { Raw.Detour.freeCrowd(crowd); crowd = undefined; track(-1); }
    if (query) { query.destroy(); query = undefined; track(-1); }
    if (tileCache) { tileCache.destroy(); tileCache = undefined; track(-1); }
    if (meshProcess) { Raw.destroy(meshProcess.raw); meshProcess = undefined; track(-1); }
    if (navMesh) { navMesh.destroy(); navMesh = undefined; track(-1); }
    agentsRaw = [];
  };

  const snap = (p: ArrayLike<number>, horizontal: number): number => {
    const sc = s();
    sc.p0[0] = p[0]; sc.p0[1] = p[1]; sc.p0[2] = p[2];
    sc.ext[0] = horizontal; sc.ext[1] = cfg.snapHalfHeight; sc.ext[2] = horizontal;
    if (!query) return 0;
    query.raw.findNearestPoly(sc.p0, sc.ext, query.defaultFilter.raw, sc.ref, sc.vec, sc.over);
    return sc.ref.value;
  };

  const nav: Navigator = {
    kind: 'recast',
    get isReady() { return navMesh !== undefined; },
    build(input: NavBuildInput): NavBuildResult {
      const outcome = buildRecastNavMesh(input);
      if (!outcome.ok) return { ok: false, diagnostics: outcome.diagnostics };
      const b = outcome.built;
      // Keep where the agents are, then swap the new navmesh in.
      const where: number[][] = agents.map((a, i) => (a.active && agentsRaw[i] ? [0, 1, 2].map((k) => agentsRaw[i].get_npos(k)) : [0, 0, 0]));
      freeWorld();
      navMesh = b.navMesh; track(1);
      if (b.tileCache) { tileCache = b.tileCache; track(1); }
      if (b.meshProcess) { meshProcess = b.meshProcess; track(1); }
      query = new NavMeshQuery(navMesh, { maxNodes: 4096 }); track(1);
      crowd = makeCrowd(navMesh, input); track(1);
      lastInput = input;
      const g = input.ground;
      if (g) groundLevel.set([g.y, input.params.cellHeight, g.min[0], g.max[0], g.min[1], g.max[1]]);
      else groundLevel.set([0, 0, 1, -1, 1, -1]);
      obstacles.clear();
      pending = false;
      // Re-add agents with the same handles (Detour fills the first free slot).
      for (let i = 0; i < agents.length; i++) {
        const raw = agentParamsRaw(agents[i].params);
        const idx = crowd.addAgent(where[i], raw);
        Raw.destroy(raw);
        agentsRaw[idx] = crowd.getEditableAgent(idx);
        locate(idx);
      }
      for (let i = 0; i < agents.length; i++) if (!agents[i].active) crowd.removeAgent(i);
      return { ok: true, stats: { buildMs: b.buildMs, tiles: b.tiles, polys: b.polys, fromStored: b.fromStored }, diagnostics: b.diagnostics };
    },
    addAgent(p, params) {
      if (!crowd || !query) return -1;
      const sc = s();
      const ref = snap(p, Math.max(2, params.radius * 4));
      if (ref === 0) return -1;
      sc.path3[0] = sc.vec.get_x(); sc.path3[1] = sc.vec.get_y(); sc.path3[2] = sc.vec.get_z();
      const raw = agentParamsRaw(params);
      const idx = crowd.addAgent(sc.path3, raw);
      Raw.destroy(raw);
      if (idx < 0) return -1;
      agents[idx] = { params, active: true };
      agentsRaw[idx] = crowd.getEditableAgent(idx);
      locate(idx);
      return idx;
    },
    removeAgent(i) {
      if (!agents[i]?.active) return;
      agents[i].active = false;
      crowd?.removeAgent(i);
    },
    setAgentParams(i, params) {
      if (!crowd || !agents[i]) return;
      agents[i].params = params;
      const raw = agentParamsRaw(params);
      crowd.updateAgentParameters(i, raw);
      Raw.destroy(raw);
    },
    setAvoidance(i, enabled) {
      const a = agentsRaw[i];
      if (!a) return;
      const params = a.get_params();
      const flags = enabled ? DT_CROWD_OBSTACLE_AVOIDANCE | (cfg.separationWeight > 0 ? DT_CROWD_SEPARATION : 0) : 0;
      if (params.get_updateFlags() !== flags) params.set_updateFlags(flags);
    },
    requestVelocity(i, v, o) {
      const sc = s();
      sc.vel3[0] = v[o]; sc.vel3[1] = v[o + 1]; sc.vel3[2] = v[o + 2];
      crowd?.requestMoveVelocity(i, sc.vel3);
    },
    requestTarget(i, t) {
      if (!crowd) return false;
      const ref = snap(t, 2);
      if (ref === 0) return false;
      const sc = s();
      sc.path3[0] = sc.vec.get_x(); sc.path3[1] = sc.vec.get_y(); sc.path3[2] = sc.vec.get_z();
      return crowd.requestMoveTarget(i, ref, sc.path3);
    },
    step(clock) {
      if (!crowd) return;
      if (pending && tileCache && navMesh) pending = !tileCache.update(navMesh).upToDate;
      crowd.update(clock.dt, undefined as unknown as RawModule.dtCrowdAgentDebugInfo);
    },
    readPosition(i, out, o) {
      const at = nposAt[i];
      if (at >= 0) {
        const h = heapModule().HEAPF32;
        out[o] = h[at]; out[o + 1] = h[at + 1]; out[o + 2] = h[at + 2];
      } else {
        const a = agentsRaw[i];
        out[o] = a.get_npos(0); out[o + 1] = a.get_npos(1); out[o + 2] = a.get_npos(2);
      }
      // Recast's voxel tops sit up to one cell height above the surface (a full cell on a
      // surface at a voxel boundary): on the scene's ground rectangle, stand on the ground.
      const y = out[o + 1] - groundLevel[0];
      if (y >= -groundLevel[1] && y <= 1.5 * groundLevel[1] && out[o] >= groundLevel[2] && out[o] <= groundLevel[3] && out[o + 2] >= groundLevel[4] && out[o + 2] <= groundLevel[5]) out[o + 1] = groundLevel[0];
    },
    readVelocity(i, out, o) {
      const at = velAt[i];
      if (at >= 0) {
        const h = heapModule().HEAPF32;
        out[o] = h[at]; out[o + 1] = h[at + 1]; out[o + 2] = h[at + 2];
        return;
      }
      const a = agentsRaw[i];
      out[o] = a.get_vel(0); out[o + 1] = a.get_vel(1); out[o + 2] = a.get_vel(2);
    },
    nudgeAgent(i, p, o) {
      const a = agentsRaw[i];
      if (!query || !a) return;
      const sc = s();
      const at = nposAt[i];
      const h = heapModule().HEAPF32;
      if (at >= 0) { sc.p1[0] = h[at]; sc.p1[1] = h[at + 1]; sc.p1[2] = h[at + 2]; } else { sc.p1[0] = a.get_npos(0); sc.p1[1] = a.get_npos(1); sc.p1[2] = a.get_npos(2); }
      const ref = snap(sc.p1, 0.5);
      if (ref === 0) return;
      sc.p0[0] = p[o]; sc.p0[1] = p[o + 1]; sc.p0[2] = p[o + 2];
      query.raw.moveAlongSurface(ref, sc.p1, sc.p0, query.defaultFilter.raw, sc.vec, sc.visited.raw, 16);
      p[o] = sc.vec.get_x(); p[o + 2] = sc.vec.get_z();
      p[o + 1] = sc.p1[1];
      // The heap view may have been replaced while the query ran: fetch it again.
      const h2 = heapModule().HEAPF32;
      if (at >= 0) { h2[at] = p[o]; h2[at + 2] = p[o + 2]; } else { a.set_npos(0, p[o]); a.set_npos(2, p[o + 2]); }
    },
    teleportAgent(i, p) {
      if (!crowd || !query || !agentsRaw[i]) return;
      const sc = s();
      sc.p0[0] = p[0]; sc.p0[1] = p[1]; sc.p0[2] = p[2];
      sc.ext[0] = 2; sc.ext[1] = cfg.snapHalfHeight; sc.ext[2] = 2;
      Raw.CrowdUtils.agentTeleport(crowd, i, sc.p0, sc.ext, query.defaultFilter.raw);
      for (let k = 0; k < 3; k++) agentsRaw[i].set_vel(k, 0);
      crowd.resetMoveTarget(i);
    },
    findPath(start, end, out, outFlags?: Uint8Array): NavPathResult {
      return findPathImpl(query, s(), cfg.snapHalfHeight, start, end, out, outFlags);
    },
    nearestPoint(p, searchRadius, out) {
      const ref = snap(p, searchRadius);
      if (ref === 0) return false;
      const v = s().vec;
      out[0] = v.get_x(); out[1] = v.get_y(); out[2] = v.get_z();
      const dx = out[0] - p[0], dz = out[2] - p[2];
      return dx * dx + dz * dz <= searchRadius * searchRadius;
    },
    isWalkableLine(a, ao, b, bo) {
      if (!query) return false;
      const sc = s();
      sc.p1[0] = a[ao]; sc.p1[1] = a[ao + 1]; sc.p1[2] = a[ao + 2];
      const ref = snap(sc.p1, 0.5);
      if (ref === 0) return false;
      sc.p0[0] = b[bo]; sc.p0[1] = b[bo + 1]; sc.p0[2] = b[bo + 2];
      query.raw.raycast(ref, sc.p1, sc.p0, query.defaultFilter.raw, 0, sc.hit, 0);
      return sc.hit.get_t() >= 1;
    },
    addObstacle(box: NavBoxDef): NavObstacleResult {
      if (!tileCache) return { ok: false, diagnostic: diagnostic('nav/obstacles-need-tilecache', ['environment', 'build', 'mode'], `build mode is '${lastInput?.params.mode ?? 'none'}'`) };
      const r = addTileCacheBox(tileCache, box, lastInput?.params.agentRadius ?? 0);
      if (!r.success) return { ok: false, diagnostic: diagnostic('nav/obstacle-failed', ['environment', 'boxes'], `tile cache refused the obstacle (status ${r.status}; at most ${lastInput?.params.maxObstacles} obstacles, 64 changes between updates)`) };
      const id = nextObstacleId++;
      obstacles.set(id, r.obstacle);
      pending = true;
      return { ok: true, id };
    },
    moveObstacle(id, box) {
      nav.removeObstacle(id);
      return nav.addObstacle(box);
    },
    removeObstacle(id) {
      const obstacle = obstacles.get(id);
      if (!tileCache || obstacle === undefined) return false;
      obstacles.delete(id);
      pending = true;
      // Pass the obstacle itself: the wrapper reads .ref from objects, and refs are objects.
      return tileCache.removeObstacle(obstacle).success;
    },
    get obstaclesPending() { return pending; },
    exportNavMesh: () => (navMesh ? packStoredNavMesh(navMesh, tileCache) : undefined),
    debugMesh() {
      if (!navMesh) return { positions: new Float32Array(0), indices: new Uint32Array(0) };
      const [positions, indices] = getNavMeshPositionsAndIndices(navMesh, 1);
      return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices) };
    },
    liveObjects: () => live,
    destroy() {
      freeWorld();
      if (scratch) { scratch.destroy(); scratch = undefined; track(-1); }
    },
  };
  return nav;
}

/** The factory the world takes (WorldEnv.navigation.navigators.recast). */
export const recastNavigatorFactory: NavigatorFactory = () => createRecastNavigator();

function findPathImpl(query: NavMeshQuery | undefined, sc: RecastScratch, halfHeight: number, start: ArrayLike<number>, end: ArrayLike<number>, out: Float64Array, outFlags: Uint8Array | undefined): NavPathResult {
  const fail: NavPathResult = { ok: false, partial: false, nCorners: 0, length: 0 };
  if (!query) return fail;
  const filter = query.defaultFilter.raw;
  sc.ext[0] = 2; sc.ext[1] = halfHeight; sc.ext[2] = 2;
  sc.p0[0] = start[0]; sc.p0[1] = start[1]; sc.p0[2] = start[2];
  query.raw.findNearestPoly(sc.p0, sc.ext, filter, sc.ref, sc.vec, sc.over);
  const startRef = sc.ref.value;
  if (startRef === 0) return fail;
  sc.p0[0] = sc.vec.get_x(); sc.p0[1] = sc.vec.get_y(); sc.p0[2] = sc.vec.get_z();
  sc.p1[0] = end[0]; sc.p1[1] = end[1]; sc.p1[2] = end[2];
  query.raw.findNearestPoly(sc.p1, sc.ext, filter, sc.ref, sc.vec, sc.over);
  const endRef = sc.ref.value;
  if (endRef === 0) return fail;
  sc.p1[0] = sc.vec.get_x(); sc.p1[1] = sc.vec.get_y(); sc.p1[2] = sc.vec.get_z();
  query.raw.findPath(startRef, endRef, sc.p0, sc.p1, filter, sc.polys.raw, sc.maxPolys);
  const nPolys = sc.polys.size;
  if (nPolys <= 0) return fail;
  const last = sc.polys.get(nPolys - 1);
  const partial = last !== endRef;
  if (partial) {
    // The end is not reachable: aim at the closest point of the last polygon reached.
    query.raw.closestPointOnPoly(last, sc.p1, sc.vec, sc.over);
    sc.p1[0] = sc.vec.get_x(); sc.p1[1] = sc.vec.get_y(); sc.p1[2] = sc.vec.get_z();
  }
  const maxCorners = Math.min(sc.maxCorners, Math.floor(out.length / 3));
  query.raw.findStraightPath(sc.p0, sc.p1, sc.polys.raw, sc.straight.raw, sc.straightFlags.raw, sc.straightRefs.raw, sc.count, maxCorners, 0);
  const n = sc.count.value;
  let length = 0;
  for (let k = 0; k < n; k++) {
    for (let c = 0; c < 3; c++) out[3 * k + c] = sc.straight.get(3 * k + c);
    if (outFlags && k < outFlags.length) outFlags[k] = sc.straightFlags.get(k);
    if (k > 0) {
      const dx = out[3 * k] - out[3 * k - 3], dy = out[3 * k + 1] - out[3 * k - 2], dz = out[3 * k + 2] - out[3 * k - 1];
      length += Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
  }
  return { ok: n > 0, partial, nCorners: n, length };
}
