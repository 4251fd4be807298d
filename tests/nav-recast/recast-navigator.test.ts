import { beforeAll, describe, expect, test } from 'vitest';
import {
  NAV_CORNER_OFFMESH, NavEnvironmentSchema, appendBoxTriangles, collectWalkableGeometry, createSceneNavigation, defaultCharacterNav, runNavScenario,
  type NavBuildInput, type NavEnvironmentDef, type Navigator,
} from '../../src/core/nav/index.ts';
import { generateTiledNavMesh } from '@recast-navigation/generators';
import { createRecastNavigator, initRecast, recastConfig, recastLiveObjects, recastNavigatorFactory } from '../../src/nav-recast/index.ts';

beforeAll(async () => { await initRecast(); });

const level = (e: unknown): NavEnvironmentDef => NavEnvironmentSchema.parse(e);
function input(env: NavEnvironmentDef, extra: Partial<NavBuildInput> = {}): NavBuildInput {
  const g = collectWalkableGeometry(env);
  return { triangles: g.triangles, ground: env.ground, boxes: env.boxes, offMeshLinks: env.offMeshLinks, params: env.build, crowd: env.crowd, maxAgents: 32, maxAgentRadius: 0.5, ...extra };
}
const withBox = (mode: 'solo' | 'tiled' | 'tilecache') => level({ ground: { min: [-10, -6], max: [10, 6] }, boxes: [{ center: [0, 1, 0], size: [2, 2, 8], rotationY: 0.3 }], build: { mode } });
const path = (nav: Navigator, a: number[], b: number[]) => {
  const out = new Float64Array(3 * 64), flags = new Uint8Array(64);
  const r = nav.findPath(a, b, out, flags);
  return { ...r, corners: Array.from({ length: r.nCorners }, (_, k) => [out[3 * k], out[3 * k + 1], out[3 * k + 2]]), flags: Array.from(flags.subarray(0, r.nCorners)) };
};

describe('the recast navigator', () => {
  for (const mode of ['solo', 'tiled', 'tilecache'] as const) {
    test(`builds a ${mode} navmesh from ground and a rotated box, and paths go around the box`, () => {
      const nav = createRecastNavigator();
      const built = nav.build(input(withBox(mode)));
      expect(built.ok).toBe(true);
      const p = path(nav, [-8, 0, 0], [8, 0, 0]);
      expect(p.ok && !p.partial).toBe(true);
      expect(p.nCorners).toBeGreaterThan(2);
      expect(p.length).toBeGreaterThan(16.2);
      // No point inside the box (or on its top) is walkable.
      const q = new Float64Array(3);
      expect(nav.nearestPoint([0, 2, 0], 0.3, q)).toBe(false);
      nav.destroy();
      expect(nav.liveObjects()).toBe(0);
    });
  }

  test('a tiled build reports its progress tile by tile and matches the library\'s own tiled generator', () => {
    const env = level({ ground: { min: [-20, -12], max: [20, 12] }, boxes: [{ center: [3, 1, 1], size: [2, 2, 6], rotationY: 0.4 }], build: { mode: 'tiled', tileSizeVoxels: 32 } });
    const seen: number[] = [];
    const nav = createRecastNavigator();
    const built = nav.build(input(env, { onProgress: (f, stage) => { if (stage === 'tiles' || stage === 'done') seen.push(f); } }));
    expect(built.ok).toBe(true);
    expect(seen.length).toBeGreaterThan(10);
    for (let k = 1; k < seen.length; k++) expect(seen[k]).toBeGreaterThanOrEqual(seen[k - 1]);
    expect(seen[seen.length - 1]).toBe(1);
    const g = collectWalkableGeometry(env);
    const pos = Array.from(g.triangles.positions), idx = Array.from(g.triangles.indices);
    appendBoxTriangles(env.boxes[0], pos, idx);
    const lib = generateTiledNavMesh(pos, idx, recastConfig(env.build));
    expect(lib.success).toBe(true);
    if (!lib.success || !built.ok) return;
    let libPolys = 0;
    for (let t = 0; t < lib.navMesh.getMaxTiles(); t++) libPolys += lib.navMesh.getTile(t).header()?.polyCount() ?? 0;
    expect(built.stats.polys).toBe(libPolys);
    lib.navMesh.destroy();
    nav.destroy();
  });

  test('a box turns the same way about +Y in every build mode', () => {
    for (const mode of ['solo', 'tilecache'] as const) {
      const nav = createRecastNavigator();
      nav.build(input(level({ ground: { min: [-6, -6], max: [6, 6] }, boxes: [{ center: [0, 1, 0], size: [0.6, 2, 7], rotationY: 0.5 }], build: { mode } })));
      const q = new Float64Array(3);
      // Local (0, 2.5) lies at (2.5 sin 0.5, 2.5 cos 0.5) in the world; its mirror image is open ground.
      const onAxis = [2.5 * Math.sin(0.5), 0, 2.5 * Math.cos(0.5)];
      expect(nav.nearestPoint(onAxis, 0.3, q)).toBe(false);
      expect(nav.nearestPoint([-onAxis[0], 0, onAxis[2]], 0.3, q)).toBe(true);
      nav.destroy();
    }
  });

  test('tile cache obstacles added, moved and removed at run time change the paths', () => {
    const nav = createRecastNavigator();
    expect(nav.build(input(level({ ground: { min: [-10, -3], max: [10, 3] }, build: { mode: 'tilecache' } }))).ok).toBe(true);
    const straight = path(nav, [-8, 0, 0], [8, 0, 0]);
    expect(straight.nCorners).toBe(2);
    const added = nav.addObstacle({ center: [0, 1, 0], size: [1, 2, 4], rotationY: 0 });
    expect(added.ok).toBe(true);
    for (let k = 0; k < 10 && nav.obstaclesPending; k++) nav.step({ dt: 1 / 60 });
    expect(path(nav, [-8, 0, 0], [8, 0, 0]).nCorners).toBeGreaterThan(2);
    if (!added.ok) return;
    const moved = nav.moveObstacle(added.id, { center: [0, 1, 2.5], size: [1, 2, 1], rotationY: 0 });
    expect(moved.ok).toBe(true);
    for (let k = 0; k < 10 && nav.obstaclesPending; k++) nav.step({ dt: 1 / 60 });
    expect(path(nav, [-8, 0, 0], [8, 0, 0]).nCorners).toBe(2);
    if (moved.ok) expect(nav.removeObstacle(moved.id)).toBe(true);
    nav.destroy();
  });

  test('obstacles cannot change without a tile cache; the diagnostic says so', () => {
    const nav = createRecastNavigator();
    nav.build(input(withBox('solo')));
    const r = nav.addObstacle({ center: [5, 1, 0], size: [1, 1, 1], rotationY: 0 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.diagnostic.code).toBe('nav/obstacles-need-tilecache');
    nav.destroy();
  });

  for (const mode of ['solo', 'tiled', 'tilecache'] as const) test(`an off-mesh link joins two islands (${mode}); the path takes it and an agent crosses it`, () => {
    const env = level({
      build: { mode },
      meshes: [{ obj: 'v -6 0 -2\nv -1 0 -2\nv -1 0 2\nv -6 0 2\nv 1 0 -2\nv 6 0 -2\nv 6 0 2\nv 1 0 2\nf 1 4 3 2\nf 5 8 7 6\n' }],
      offMeshLinks: [{ start: [-1.6, 0, 0], end: [1.6, 0, 0] }],
    });
    const nav = createRecastNavigator();
    expect(nav.build(input(env)).ok).toBe(true);
    const p = path(nav, [-4, 0, 0], [4, 0, 0]);
    expect(p.ok && !p.partial).toBe(true);
    expect(p.flags.some((f) => (f & NAV_CORNER_OFFMESH) !== 0)).toBe(true);
    nav.destroy();
    const root = { position: Float64Array.of(-4, 0, 0), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    const scene = createSceneNavigation(env, [{ id: 'a', nav: defaultCharacterNav({ goals: [[4, 0, 0]] }), root }], { navigators: { recast: recastNavigatorFactory } });
    const m = runNavScenario(scene.layer!, { durationS: 20, step: (f) => scene.step({ dt: 1 / 60, frame: f, time: f / 60 }) });
    expect(m.arrived).toBe(1);
    expect(root.position[0]).toBeGreaterThan(3.5);
    scene.dispose();
  });

  test('a stored navmesh (base64 in the scene) opens without building and gives the same paths', () => {
    for (const mode of ['solo', 'tilecache'] as const) {
      const env = withBox(mode);
      const first = createSceneNavigation(env, [], { navigators: { recast: recastNavigatorFactory } });
      const stored = first.exportNavMeshBase64();
      expect(stored).toBeTruthy();
      const again = createSceneNavigation({ ...env, navmesh: stored }, [], { navigators: { recast: recastNavigatorFactory } });
      expect(again.buildStats?.fromStored).toBe(true);
      expect(again.diagnostics).toEqual([]);
      const a = path(first.navigator!, [-8, 0, 1], [8, 0, -1]), b = path(again.navigator!, [-8, 0, 1], [8, 0, -1]);
      expect(b.corners).toEqual(a.corners);
      first.dispose(); again.dispose();
    }
    const bad = createSceneNavigation({ ...withBox('solo'), navmesh: 'AAAAAAAA' }, [], { navigators: { recast: recastNavigatorFactory } });
    expect(bad.diagnostics.map((d) => d.code)).toContain('nav/stored-navmesh-invalid');
    expect(bad.navigator?.isReady).toBe(true);
    bad.dispose();
  });

  test('empty, degenerate and oversized levels give diagnostics, not a WASM abort', () => {
    const nav = createRecastNavigator();
    const empty = nav.build(input(level({})));
    expect(empty.ok).toBe(false);
    expect(empty.diagnostics[0].code).toBe('nav/empty-level');
    const flat = nav.build(input(level({}), { triangles: { positions: Float32Array.of(0, 0, 0, 1, 0, 0, 2, 0, 0), indices: Uint32Array.of(0, 1, 2) } }));
    expect(flat.diagnostics[0].code).toBe('nav/degenerate-level');
    const badIndex = nav.build(input(level({}), { triangles: { positions: Float32Array.of(0, 0, 0, 1, 0, 0, 0, 0, 1), indices: Uint32Array.of(0, 1, 99) } }));
    expect(badIndex.diagnostics[0].code).toBe('nav/degenerate-level');
    const huge = nav.build(input(level({ ground: { min: [-5000, -5000], max: [5000, 5000] }, build: { cellSize: 0.05 } })));
    expect(huge.diagnostics[0].code).toBe('nav/level-too-large');
    const tooSmall = nav.build(input(level({ ground: { min: [0, 0], max: [0.5, 0.5] } })));
    expect(tooSmall.ok).toBe(false);
    expect(nav.isReady).toBe(false);
    nav.destroy();
  });

  test('a failed rebuild leaves the previous navmesh and its agents working', () => {
    const nav = createRecastNavigator();
    expect(nav.build(input(withBox('solo'))).ok).toBe(true);
    const agent = nav.addAgent([-8, 0, 0], { radius: 0.4, height: 1.8, maxSpeed: 1.3, maxAcceleration: 4 });
    expect(agent).toBeGreaterThanOrEqual(0);
    const failed = nav.build(input(level({})));
    expect(failed.ok).toBe(false);
    expect(nav.isReady).toBe(true);
    expect(path(nav, [-8, 0, 0], [8, 0, 0]).ok).toBe(true);
    const v = Float64Array.of(1, 0, 0), p = new Float64Array(3);
    for (let k = 0; k < 60; k++) { nav.requestVelocity(agent, v, 0); nav.step({ dt: 1 / 60 }); }
    nav.readPosition(agent, p, 0);
    expect(p[0]).toBeGreaterThan(-7.6);
    // A good rebuild keeps the agent where it was.
    expect(nav.build(input(withBox('tiled'))).ok).toBe(true);
    const q = new Float64Array(3);
    nav.readPosition(agent, q, 0);
    expect(Math.hypot(q[0] - p[0], q[2] - p[2])).toBeLessThan(0.05);
    nav.destroy();
  });

  test('scene navigation rebuilds with a changed level, and a failed rebuild keeps agents walking', () => {
    const env = level({ ground: { min: [-10, -3], max: [10, 3] } });
    const root = { position: Float64Array.of(-8, 0, 0), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    const scene = createSceneNavigation(env, [{ id: 'a', nav: defaultCharacterNav({ goals: [[8, 0, 0]] }), root }], { navigators: { recast: recastNavigatorFactory } });
    let f = 0;
    const step = (n: number) => { for (let k = 0; k < n; k++, f++) scene.step({ dt: 1 / 60, frame: f, time: f / 60 }); };
    step(60);
    const bad = scene.rebuild(level({}));
    expect(bad.ok).toBe(false);
    expect(bad.diagnostics[0].code).toBe('nav/empty-level');
    const x0 = root.position[0];
    step(60);
    expect(root.position[0]).toBeGreaterThan(x0 + 0.8);
    // A wall across most of the corridor: the agent replans around it.
    const walled = level({ ground: { min: [-10, -3], max: [10, 3] }, boxes: [{ center: [2, 1, -0.8], size: [0.4, 2, 4.4] }] });
    expect(scene.rebuild(walled).ok).toBe(true);
    let maxZ = 0;
    for (let k = 0; k < 60 * 15; k++) { step(1); maxZ = Math.max(maxZ, root.position[2]); }
    expect(maxZ).toBeGreaterThan(1.4);
    expect(scene.layer!.status(0)).toBe('arrived');
    scene.dispose();
  });

  test('every avoidance quality preset builds and steers', () => {
    for (const avoidanceQuality of ['low', 'medium', 'good', 'high'] as const) {
      const env = level({ ground: { min: [-10, -5], max: [10, 5] }, crowd: { avoidanceQuality } });
      const roots = [[-6, 0], [6, 0]].map(([x, z]) => ({ position: Float64Array.of(x, 0, z), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 }));
      const scene = createSceneNavigation(env, [
        { id: 'a', nav: defaultCharacterNav({ goals: [[6, 0, 0]] }), root: roots[0] },
        { id: 'b', nav: defaultCharacterNav({ goals: [[-6, 0, 0]] }), root: roots[1] },
      ], { navigators: { recast: recastNavigatorFactory } });
      const m = runNavScenario(scene.layer!, { durationS: 20, step: (f) => scene.step({ dt: 1 / 60, frame: f, time: f / 60 }) });
      expect(m.arrived).toBe(2);
      scene.dispose();
    }
  });

  test('every native object is freed when the navigators are destroyed', () => {
    expect(recastLiveObjects()).toBe(0);
  });
});
