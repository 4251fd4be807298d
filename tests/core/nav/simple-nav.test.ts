import { describe, expect, test } from 'vitest';
import {
  NavEnvironmentSchema, createSceneNavigation, defaultCharacterNav, orientRoot, runNavScenario,
  type NavCharacterInput, type NavEvent, type SceneNavigation,
} from '../../../src/core/nav/index.ts';
import type { RootState } from '../../../src/core/coordinator/index.ts';

const root = (x: number, z: number, heading = 0): RootState => ({ position: Float64Array.of(x, 0, z), velocity: new Float64Array(3), heading, angularVelocity: 0 });

function simpleScene(env: Record<string, unknown>, agents: { id: string; at: [number, number]; goals: [number, number, number][] }[]): { nav: SceneNavigation; roots: RootState[] } {
  const environment = NavEnvironmentSchema.parse({ navigator: 'simple', ...env });
  const roots = agents.map((a) => root(a.at[0], a.at[1]));
  const chars: NavCharacterInput[] = agents.map((a, i) => ({ id: a.id, nav: defaultCharacterNav({ goals: a.goals }), root: roots[i] }));
  return { nav: createSceneNavigation(environment, chars), roots };
}

const stepper = (nav: SceneNavigation) => (f: number) => nav.step({ dt: 1 / 60, frame: f, time: f / 60 });

describe('the simple navigator behind the Navigator interface', () => {
  test('two agents swap places on open ground and arrive, without overlapping', () => {
    const { nav, roots } = simpleScene({ ground: { min: [-10, -10], max: [10, 10] } }, [
      { id: 'a', at: [-6, 0.1], goals: [[6, 0, 0]] },
      { id: 'b', at: [6, -0.1], goals: [[-6, 0, 0]] },
    ]);
    expect(nav.diagnostics).toEqual([]);
    const layer = nav.layer!;
    const m = runNavScenario(layer, { durationS: 30, step: stepper(nav) });
    expect(m.arrived).toBe(2);
    expect(m.maxOverlap).toBeLessThanOrEqual(0.1);
    expect(Math.hypot(roots[0].position[0] - 6, roots[0].position[2])).toBeLessThan(0.3);
    expect(m.meanPathRatio).toBeGreaterThan(0.95);
    expect(m.meanPathRatio).toBeLessThan(1.1);
  });

  test('agents walk around a box obstacle and never stand inside it', () => {
    const { nav } = simpleScene({ ground: { min: [-10, -10], max: [10, 10] }, boxes: [{ center: [0, 1, 0], size: [2, 2, 2] }] }, [
      { id: 'a', at: [-6, 0.3], goals: [[6, 0, 0.3]] },
    ]);
    const m = runNavScenario(nav.layer!, { durationS: 30, step: stepper(nav), boxes: [{ center: [0, 1, 0], size: [2, 2, 2], rotationY: 0 }] });
    expect(m.arrived).toBe(1);
    expect(m.obstacleCollisions).toBe(0);
  });

  test('a goal just off the ground moves to the nearest walkable point; one far off is unreachable', () => {
    const { nav } = simpleScene({ ground: { min: [-5, -5], max: [5, 5] } }, [
      { id: 'near', at: [0, 0], goals: [[5.5, 0, 0]] },
      { id: 'far', at: [0, 2], goals: [[30, 0, 2]] },
    ]);
    const events: NavEvent[] = [];
    const off = nav.layer!.onEvent((e) => events.push(e));
    runNavScenario(nav.layer!, { durationS: 20, step: stepper(nav) });
    off();
    expect(events.find((e) => e.id === 'near' && e.type === 'goal-moved')?.diagnostic?.code).toBe('nav/goal-moved');
    expect(nav.layer!.status(nav.agentOf('near'))).toBe('arrived');
    const failed = events.find((e) => e.id === 'far' && e.type === 'failed');
    expect(failed?.diagnostic?.code).toBe('nav/goal-unreachable');
    expect(nav.layer!.status(nav.agentOf('far'))).toBe('failed');
  });

  test('an agent that walks into a wall and makes no progress reports failure instead of pushing forever', () => {
    // The simple navigator's straight lines run into the long wall; the layer gives up.
    const { nav } = simpleScene({ ground: { min: [-10, -10], max: [10, 10] }, boxes: [{ center: [0, 1, 0], size: [1, 2, 19.8] }] }, [
      { id: 'a', at: [-5, 0], goals: [[5, 0, 0]] },
    ]);
    const events: NavEvent[] = [];
    nav.layer!.onEvent((e) => events.push(e));
    runNavScenario(nav.layer!, { durationS: 40, step: stepper(nav) });
    expect(events.map((e) => e.type)).toContain('failed');
    expect(events.find((e) => e.type === 'failed')?.diagnostic?.code).toBe('nav/stuck');
  });

  test('an agent walks its goals in order and reports each one', () => {
    const { nav } = simpleScene({ ground: { min: [-10, -10], max: [10, 10] } }, [
      { id: 'a', at: [0, 0], goals: [[3, 0, 0], [3, 0, 3], [0, 0, 3]] },
    ]);
    const reached: number[] = [];
    nav.layer!.onEvent((e) => { if (e.type === 'goal-reached') reached.push(e.goalIndex); });
    const m = runNavScenario(nav.layer!, { durationS: 30, step: stepper(nav) });
    expect(reached).toEqual([0, 1, 2]);
    expect(m.arrived).toBe(1);
  });

  test('a level without ground gives a diagnostic and no navigation, not a crash', () => {
    const { nav } = simpleScene({}, [{ id: 'a', at: [0, 0], goals: [[1, 0, 0]] }]);
    expect(nav.layer).toBeUndefined();
    expect(nav.diagnostics.map((d) => d.code)).toContain('nav/empty-level');
    nav.step({ dt: 1 / 60, frame: 0, time: 0 });
  });
});

describe('the root as a point mass', () => {
  test('speed stays under the maximum, acceleration under its limit, and the agent slows on arrival', () => {
    const { nav, roots } = simpleScene({ ground: { min: [-10, -10], max: [10, 10] } }, [{ id: 'a', at: [-5, 0], goals: [[5, 0, 0]] }]);
    const speeds: number[] = [];
    for (let f = 0; f < 60 * 15; f++) {
      nav.step({ dt: 1 / 60, frame: f, time: f / 60 });
      speeds.push(Math.hypot(roots[0].velocity[0], roots[0].velocity[2]));
    }
    const nav0 = defaultCharacterNav();
    expect(Math.max(...speeds)).toBeLessThanOrEqual(nav0.maxSpeed + 1e-9);
    for (let k = 1; k < speeds.length; k++) expect(Math.abs(speeds[k] - speeds[k - 1]) * 60).toBeLessThanOrEqual(nav0.maxAcceleration + 1e-6);
    // Cruising at top speed, then slower near the goal, then stopped.
    expect(speeds[60 * 4]).toBeCloseTo(nav0.maxSpeed, 2);
    const nearGoal = speeds.findIndex((_, k) => k > 60 && roots[0].position[0] > 4.3);
    expect(nearGoal === -1 || speeds[nearGoal] < nav0.maxSpeed).toBe(true);
    expect(speeds[speeds.length - 1]).toBeLessThan(0.05);
    expect(nav.layer!.status(0)).toBe('arrived');
  });

  test('orientation rules turn the heading at the turning rate and report the angular velocity', () => {
    const r = root(0, 0, 0);
    r.velocity[0] = 1; // moving along +X: heading pi/2
    orientRoot(r, { orientation: 'face-motion', turnRate: 2 }, { dt: 0.1 });
    expect(r.heading).toBeCloseTo(0.2, 9);
    expect(r.angularVelocity).toBeCloseTo(2, 9);
    for (let k = 0; k < 20; k++) orientRoot(r, { orientation: 'face-motion', turnRate: 2 }, { dt: 0.1 });
    expect(Math.abs(r.heading - Math.PI / 2)).toBeLessThan(1e-5);
    expect(Math.abs(r.angularVelocity)).toBeLessThan(1e-3);
    orientRoot(r, { orientation: 'face-target', turnRate: 100, faceTarget: [0, 0, -5] }, { dt: 0.1 });
    expect(Math.abs(Math.abs(r.heading) - Math.PI)).toBeLessThan(1e-5);
    const h = r.heading;
    orientRoot(r, { orientation: 'keep-heading', turnRate: 100 }, { dt: 0.1 });
    expect(r.heading).toBe(h);
    expect(r.angularVelocity).toBe(0);
  });
});
