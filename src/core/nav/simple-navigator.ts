/**
 * The simple Navigator: no navmesh, straight-line paths over the ground rectangle, local
 * separation between agents and push-out from box obstacles. It exists to show that the
 * Navigator interface can be swapped (DESIGN.md section 6) and as a cheap fallback for flat,
 * open scenes. Meshes and off-mesh links are ignored (with a warning). No native memory.
 *
 * Agent state is struct-of-arrays, 3 floats per agent for vectors:
 *   pos, vel, want (requested velocity), target (target mode only); dv holds this step's
 *   velocity change (x, z), applied after every agent has looked at its neighbours.
 */
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import { BOX_STRIDE, compileBox, pushOutOfBox, segmentHitsBox } from './boxes.ts';
import type { NavBoxDef, NavGroundDef } from './nav-schema.ts';
import type { NavAgentParams, NavBuildInput, NavBuildResult, NavObstacleResult, NavPathResult, Navigator } from './navigator.ts';
import { createSpatialGrid, type SpatialGrid } from './spatial-grid.ts';

/** Options of the simple navigator. */
export interface SimpleNavigatorConfig {
  /** Extra distance beyond touching at which separation starts, metres. */
  readonly separationMargin: number;
  /** Strength of separation, as a fraction of the agent's top speed. */
  readonly separationWeight: number;
  /**
   * Wall clock in ms for the build time in the stats, injected by the host (core reads no
   * clock of its own); without one, buildMs is NaN.
   */
  readonly now: () => number;
}

/** Defaults of {@link SimpleNavigatorConfig}. */
export const simpleNavigatorDefaults: SimpleNavigatorConfig = { separationMargin: 0.3, separationWeight: 1, now: () => NaN };

const MODE_NONE = 0, MODE_VELOCITY = 1, MODE_TARGET = 2;

/** Makes a simple navigator; call build() before adding agents. */
export function createSimpleNavigator(config: Partial<SimpleNavigatorConfig> = {}): Navigator {
  const cfg = { ...simpleNavigatorDefaults, ...config };
  let ready = false;
  let cap = 0;
  let ground: NavGroundDef | undefined;
  let erode = 0.4;
  let pos = new Float64Array(0), vel = new Float64Array(0), want = new Float64Array(0), target = new Float64Array(0), dv = new Float64Array(0);
  let radius = new Float64Array(0), maxSpeed = new Float64Array(0), maxAccel = new Float64Array(0);
  let active = new Uint8Array(0), mode = new Uint8Array(0), avoid = new Uint8Array(0);
  let grid: SpatialGrid = createSpatialGrid(1, 2);
  let near = new Int32Array(64);
  let boxes = new Float64Array(0);
  let boxUsed = new Uint8Array(0);
  let nAgents = 0;
  const tmp = new Float64Array(3);

  // Radii are read from arrays (radius[i], or erodeR[0] for the navmesh's own erosion) so that
  // no double is boxed across these per-frame calls.
  const erodeR = new Float64Array(1);
  const clampToWalkable = (p: Float64Array, o: number, radii: Float64Array, ri: number): void => {
    const r = radii[ri];
    if (ground) {
      const x0 = ground.min[0] + r, x1 = ground.max[0] - r, z0 = ground.min[1] + r, z1 = ground.max[1] - r;
      p[o] = x0 > x1 ? 0.5 * (x0 + x1) : p[o] < x0 ? x0 : p[o] > x1 ? x1 : p[o];
      p[o + 2] = z0 > z1 ? 0.5 * (z0 + z1) : p[o + 2] < z0 ? z0 : p[o + 2] > z1 ? z1 : p[o + 2];
      p[o + 1] = ground.y;
    }
    for (let pass = 0; pass < 2; pass++) {
      for (let b = 0; b < boxUsed.length; b++) if (boxUsed[b] === 1) pushOutOfBox(boxes, BOX_STRIDE * b, radii, ri, p, o);
    }
  };

  const addBox = (box: NavBoxDef): number => {
    for (let b = 0; b < boxUsed.length; b++) {
      if (boxUsed[b] === 0) {
        compileBox(box, boxes, BOX_STRIDE * b);
        boxUsed[b] = 1;
        return b;
      }
    }
    return -1;
  };

  const nav: Navigator = {
    kind: 'simple',
    get isReady() { return ready; },
    build(input: NavBuildInput): NavBuildResult {
      const diagnostics: Diagnostic[] = [];
      if (!input.ground) return { ok: false, diagnostics: [diagnostic('nav/empty-level', ['environment', 'ground'], 'the simple navigator needs a ground rectangle')] };
      const g = input.ground;
      if (!(g.max[0] > g.min[0]) || !(g.max[1] > g.min[1])) {
        return { ok: false, diagnostics: [diagnostic('nav/degenerate-level', ['environment', 'ground'], 'the ground rectangle has no area')] };
      }
      if (input.triangles.indices.length > 6 || input.offMeshLinks.length > 0) {
        diagnostics.push(diagnostic('nav/simple-ignores-meshes', ['environment', 'navigator'], 'the simple navigator ignores meshes and off-mesh links'));
      }
      const t0 = cfg.now();
      ground = g;
      erode = input.params.agentRadius;
      erodeR[0] = erode;
      const oldCap = cap;
      cap = Math.max(input.maxAgents, oldCap);
      if (cap !== oldCap) {
        const grow = (a: Float64Array, k: number): Float64Array<ArrayBuffer> => { const b = new Float64Array(k * cap); b.set(a); return b; };
        pos = grow(pos, 3); vel = grow(vel, 3); want = grow(want, 3); target = grow(target, 3); dv = grow(dv, 2);
        radius = grow(radius, 1); maxSpeed = grow(maxSpeed, 1); maxAccel = grow(maxAccel, 1);
        const a2 = new Uint8Array(cap); a2.set(active); active = a2;
        const m2 = new Uint8Array(cap); m2.set(mode); mode = m2;
        const v2 = new Uint8Array(cap); v2.set(avoid); avoid = v2;
      }
      const cell = Math.max(1, 2 * input.maxAgentRadius + cfg.separationMargin);
      grid = createSpatialGrid(cap, cell);
      near = new Int32Array(64);
      const nBoxes = input.boxes.length + input.params.maxObstacles;
      boxes = new Float64Array(BOX_STRIDE * nBoxes);
      boxUsed = new Uint8Array(nBoxes);
      for (const b of input.boxes) addBox(b);
      ready = true;
      return { ok: true, stats: { buildMs: cfg.now() - t0, tiles: 1, polys: 2, fromStored: false }, diagnostics };
    },
    addAgent(p, params: NavAgentParams) {
      if (!ready) return -1;
      let i = -1;
      for (let k = 0; k < cap; k++) if (active[k] === 0) { i = k; break; }
      if (i < 0) return -1;
      active[i] = 1;
      avoid[i] = 1;
      mode[i] = MODE_NONE;
      pos[3 * i] = p[0]; pos[3 * i + 1] = p[1]; pos[3 * i + 2] = p[2];
      vel.fill(0, 3 * i, 3 * i + 3);
      want.fill(0, 3 * i, 3 * i + 3);
      nav.setAgentParams(i, params);
      clampToWalkable(pos, 3 * i, radius, i);
      if (i >= nAgents) nAgents = i + 1;
      return i;
    },
    removeAgent(i) { active[i] = 0; },
    setAgentParams(i, params) {
      radius[i] = params.radius; maxSpeed[i] = params.maxSpeed; maxAccel[i] = params.maxAcceleration;
    },
    setAvoidance(i, enabled) { avoid[i] = enabled ? 1 : 0; },
    requestVelocity(i, v, o) {
      mode[i] = MODE_VELOCITY;
      want[3 * i] = v[o]; want[3 * i + 1] = 0; want[3 * i + 2] = v[o + 2];
    },
    requestTarget(i, t) {
      tmp[0] = t[0]; tmp[1] = t[1]; tmp[2] = t[2];
      clampToWalkable(tmp, 0, radius, i);
      target.set(tmp, 3 * i);
      mode[i] = MODE_TARGET;
      return true;
    },
    step(clock) {
      const dt = clock.dt;
      grid.rebuild(pos, active, nAgents);
      for (let i = 0; i < nAgents; i++) {
        if (active[i] === 0) continue;
        let wx = 0, wz = 0;
        if (mode[i] === MODE_VELOCITY) { wx = want[3 * i]; wz = want[3 * i + 2]; }
        else if (mode[i] === MODE_TARGET) {
          const dx = target[3 * i] - pos[3 * i], dz = target[3 * i + 2] - pos[3 * i + 2];
          const d = Math.sqrt(dx * dx + dz * dz);
          const slow = 2 * radius[i];
          const speed = maxSpeed[i] * (d < slow ? d / slow : 1);
          if (d > 1e-6) { wx = (dx / d) * speed; wz = (dz / d) * speed; }
        }
        // Local separation: a push away from every neighbour closer than touching + margin.
        const nn = avoid[i] === 1 ? grid.queryAround(i, near) : 0;
        for (let k = 0; k < nn; k++) {
          const j = near[k];
          if (j === i) continue;
          const dx = pos[3 * i] - pos[3 * j], dz = pos[3 * i + 2] - pos[3 * j + 2];
          const reach = radius[i] + radius[j] + cfg.separationMargin;
          const d2 = dx * dx + dz * dz;
          if (d2 >= reach * reach) continue;
          const d = Math.sqrt(d2);
          const w = cfg.separationWeight * maxSpeed[i] * (1 - d / reach);
          if (d > 1e-9) { wx += (dx / d) * w; wz += (dz / d) * w; } else { wx += (i < j ? w : -w); }
        }
        const ws = Math.sqrt(wx * wx + wz * wz);
        if (ws > maxSpeed[i]) { wx *= maxSpeed[i] / ws; wz *= maxSpeed[i] / ws; }
        let ax = wx - vel[3 * i], az = wz - vel[3 * i + 2];
        const a = Math.sqrt(ax * ax + az * az), amax = maxAccel[i] * dt;
        if (a > amax) { ax *= amax / a; az *= amax / a; }
        dv[2 * i] = ax;
        dv[2 * i + 1] = az;
      }
      for (let i = 0; i < nAgents; i++) {
        if (active[i] === 0) continue;
        vel[3 * i] += dv[2 * i];
        vel[3 * i + 2] += dv[2 * i + 1];
        const px = pos[3 * i], pz = pos[3 * i + 2];
        pos[3 * i] += vel[3 * i] * dt;
        pos[3 * i + 2] += vel[3 * i + 2] * dt;
        clampToWalkable(pos, 3 * i, radius, i);
        // Keep the velocity the agent really had (a wall stops it).
        vel[3 * i] = (pos[3 * i] - px) / dt;
        vel[3 * i + 2] = (pos[3 * i + 2] - pz) / dt;
      }
    },
    readPosition(i, out, o) { out[o] = pos[3 * i]; out[o + 1] = pos[3 * i + 1]; out[o + 2] = pos[3 * i + 2]; },
    readVelocity(i, out, o) { out[o] = vel[3 * i]; out[o + 1] = vel[3 * i + 1]; out[o + 2] = vel[3 * i + 2]; },
    nudgeAgent(i, p, o) {
      clampToWalkable(p, o, radius, i);
      pos[3 * i] = p[o]; pos[3 * i + 1] = p[o + 1]; pos[3 * i + 2] = p[o + 2];
    },
    teleportAgent(i, p) {
      tmp[0] = p[0]; tmp[1] = p[1]; tmp[2] = p[2];
      clampToWalkable(tmp, 0, radius, i);
      pos.set(tmp, 3 * i);
      vel.fill(0, 3 * i, 3 * i + 3);
      mode[i] = MODE_NONE;
    },
    findPath(start, end, out): NavPathResult {
      if (!ready || out.length < 6) return { ok: false, partial: false, nCorners: 0, length: 0 };
      for (let k = 0; k < 3; k++) { out[k] = start[k]; out[3 + k] = end[k]; }
      clampToWalkable(out, 0, erodeR, 0);
      clampToWalkable(out, 3, erodeR, 0);
      const dx = out[3] - out[0], dz = out[5] - out[2];
      const moved = Math.abs(out[3] - end[0]) + Math.abs(out[5] - end[2]) > 1e-6;
      return { ok: true, partial: moved, nCorners: 2, length: Math.sqrt(dx * dx + dz * dz) };
    },
    nearestPoint(p, searchRadius, out) {
      if (!ready) return false;
      out[0] = p[0]; out[1] = p[1]; out[2] = p[2];
      clampToWalkable(out, 0, erodeR, 0);
      const dx = out[0] - p[0], dz = out[2] - p[2];
      return dx * dx + dz * dz <= searchRadius * searchRadius;
    },
    isWalkableLine(a, ao, b, bo) {
      for (let k = 0; k < boxUsed.length; k++) {
        if (boxUsed[k] === 1 && segmentHitsBox(boxes, BOX_STRIDE * k, erodeR, 0, a, ao, b, bo)) return false;
      }
      return true;
    },
    addObstacle(box): NavObstacleResult {
      const id = ready ? addBox(box) : -1;
      if (id < 0) return { ok: false, diagnostic: diagnostic('nav/obstacle-failed', ['environment', 'boxes'], `no room for another obstacle (maxObstacles ${boxUsed.length})`) };
      return { ok: true, id };
    },
    moveObstacle(id, box) {
      if (id < 0 || id >= boxUsed.length || boxUsed[id] === 0) return { ok: false, diagnostic: diagnostic('nav/obstacle-failed', ['environment', 'boxes'], `no obstacle ${id}`) };
      compileBox(box, boxes, BOX_STRIDE * id);
      return { ok: true, id };
    },
    removeObstacle(id) {
      if (id < 0 || id >= boxUsed.length || boxUsed[id] === 0) return false;
      boxUsed[id] = 0;
      return true;
    },
    obstaclesPending: false,
    exportNavMesh: () => undefined,
    debugMesh() {
      if (!ground) return { positions: new Float32Array(0), indices: new Uint32Array(0) };
      const [x0, z0] = ground.min, [x1, z1] = ground.max, y = ground.y;
      return { positions: Float32Array.of(x0, y, z0, x1, y, z0, x1, y, z1, x0, y, z1), indices: Uint32Array.of(0, 2, 1, 0, 3, 2) };
    },
    liveObjects: () => 0,
    destroy() { ready = false; nAgents = 0; active.fill(0); },
  };
  return nav;
}
