/**
 * The scenario tests of issue 5, on the recast navigator: every agent arrives within the
 * scenario's stated time, and no two agents ever overlap by more than 10% of the sum of
 * their radii. Agents have radius 0.4 m and top speed 1.3 m/s.
 */
import { beforeAll, describe, expect, test } from 'vitest';
import { collectWalkableGeometry, createSceneNavigation, runNavScenario, type NavLayerConfig, type NavMetrics } from '../../src/core/nav/index.ts';
import { createRecastNavigator, initRecast, recastLiveObjects, recastNavigatorFactory } from '../../src/nav-recast/index.ts';
import { circleSwap, crossingStreams, crowdedGoals, doorway40, narrowCorridor, oncomingCorridor, type NavScenarioDef } from './scenario-fixtures.ts';

beforeAll(async () => { await initRecast(); });

function run(sc: NavScenarioDef, layer?: Partial<NavLayerConfig>): NavMetrics {
  const roots = sc.characters.map((c) => ({ position: Float64Array.from(c.position), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 }));
  const nav = createSceneNavigation(sc.environment, sc.characters.map((c, i) => ({ id: c.id, nav: c.nav, root: roots[i] })), { navigators: { recast: recastNavigatorFactory }, layer });
  expect(nav.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  const m = runNavScenario(nav.layer!, { durationS: sc.arriveWithinS, boxes: sc.environment.boxes, step: (f) => nav.step({ dt: 1 / 60, frame: f, time: f / 60 }) });
  nav.dispose();
  return m;
}

function expectArrivedWithoutOverlap(sc: NavScenarioDef): void {
  const m = run(sc);
  expect(m.arrived, `${sc.name}: ${JSON.stringify(m)}`).toBe(sc.characters.length);
  expect(m.simSeconds).toBeLessThanOrEqual(sc.arriveWithinS);
  expect(m.maxOverlap).toBeLessThanOrEqual(0.1);
  expect(m.maxPathWaitFrames).toBeLessThanOrEqual(15);
}

describe('navigation scenarios (recast)', () => {
  test('oncoming: two agents head-on in a 3 m corridor both arrive within 20 s', () => expectArrivedWithoutOverlap(oncomingCorridor()));
  test('a corridor barely wide enough (1.8 m): two agents meeting both arrive within 25 s', () => expectArrivedWithoutOverlap(narrowCorridor()));
  test('crossing: two streams of 10 at right angles all arrive within 40 s', () => expectArrivedWithoutOverlap(crossingStreams()));
  test('a 1.6 m doorway: 40 agents all pass and arrive within 120 s', () => expectArrivedWithoutOverlap(doorway40()));
  test('six agents whose goals lie within a metre of each other all arrive within 30 s', () => expectArrivedWithoutOverlap(crowdedGoals()));
  test('a 250-agent circle swap: all arrive within 240 s and never overlap by more than 10%', () => expectArrivedWithoutOverlap(circleSwap(250)), 120_000);

  // The library alone: Detour's own path following (requestTarget) with the Recast demo's
  // separation weight of 2, no navigation layer. It stalls where the layer does not.
  function detourAlone(sc: NavScenarioDef): number {
    const nav = createRecastNavigator({ separationWeight: 2 });
    const g = collectWalkableGeometry(sc.environment);
    nav.build({ triangles: g.triangles, ground: sc.environment.ground, boxes: sc.environment.boxes, offMeshLinks: [], params: sc.environment.build, crowd: sc.environment.crowd, maxAgents: 64, maxAgentRadius: 0.5 });
    const handles = sc.characters.map((c) => { const h = nav.addAgent(c.position, c.nav); nav.requestTarget(h, c.nav.goals[0]); return h; });
    for (let f = 0; f < sc.arriveWithinS * 60; f++) nav.step({ dt: 1 / 60 });
    const p = new Float64Array(3);
    const arrived = sc.characters.filter((c, i) => { nav.readPosition(handles[i], p, 0); return Math.hypot(p[0] - c.nav.goals[0][0], p[2] - c.nav.goals[0][2]) < 0.5; }).length;
    nav.destroy();
    return arrived;
  }

  test('Detour alone stalls face to face in the narrow corridor and short of crowded goals', () => {
    expect(detourAlone(narrowCorridor())).toBeLessThan(2);
    expect(detourAlone(crowdedGoals())).toBeLessThan(6);
  });

  test('no native objects are left behind', () => expect(recastLiveObjects()).toBe(0));
});
