/**
 * The scenario levels of issue 5 as data: each builds an environment and characters (radius
 * 0.4 m, top speed 1.3 m/s unless said otherwise) and states the time every agent must have
 * arrived by. Shared by the scenario tests and the JSON files in public/assets/scenes/nav.
 */
import { NavEnvironmentSchema, defaultCharacterNav, type CharacterNavDef, type NavEnvironmentDef } from '../../src/core/nav/index.ts';

/** A scenario: level, agents and its arrival deadline. */
export interface NavScenarioDef {
  readonly name: string;
  readonly environment: NavEnvironmentDef;
  readonly characters: readonly { readonly id: string; readonly position: [number, number, number]; readonly nav: CharacterNavDef }[];
  /** Every agent must have arrived within this many simulated seconds. */
  readonly arriveWithinS: number;
}

type V3 = [number, number, number];
const agent = (id: string, position: V3, goals: V3[], extra: Partial<CharacterNavDef> = {}) => ({ id, position, nav: defaultCharacterNav({ goals, ...extra }) });
const env = (e: unknown): NavEnvironmentDef => NavEnvironmentSchema.parse(e);
const pad = (k: number) => String(k).padStart(3, '0');

/** Two agents head-on in a 3 m wide, 20 m long corridor. */
export function oncomingCorridor(): NavScenarioDef {
  return {
    name: 'oncoming-corridor',
    environment: env({ ground: { min: [-10, -1.5], max: [10, 1.5] } }),
    characters: [agent('a', [-8, 0, 0], [[8, 0, 0]]), agent('b', [8, 0, 0], [[-8, 0, 0]])],
    arriveWithinS: 20,
  };
}

/** Two agents meeting in a corridor 1.8 m wide: 0.2 m more than two agents need. */
export function narrowCorridor(): NavScenarioDef {
  return {
    name: 'narrow-corridor',
    environment: env({ ground: { min: [-8, -0.9], max: [8, 0.9] } }),
    characters: [agent('a', [-6, 0, 0], [[6, 0, 0]]), agent('b', [6, 0, 0], [[-6, 0, 0]])],
    arriveWithinS: 25,
  };
}

/** Two streams of 10 crossing at right angles on open ground. */
export function crossingStreams(): NavScenarioDef {
  const chars = [];
  for (let k = 0; k < 10; k++) {
    const back = 1.2 * Math.floor(k / 2), side = k % 2 === 0 ? -0.7 : 0.7;
    // Goals 2 m apart, so agents that arrived first leave gaps for those behind.
    const gBack = 2 * Math.floor(k / 2), gSide = k % 2 === 0 ? -1 : 1;
    chars.push(agent(`ew-${pad(k)}`, [-10 - back, 0, side], [[16 - gBack, 0, gSide]]));
    chars.push(agent(`sn-${pad(k)}`, [side, 0, -10 - back], [[gSide, 0, 16 - gBack]]));
  }
  return { name: 'crossing-streams', environment: env({ ground: { min: [-20, -20], max: [20, 20] } }), characters: chars, arriveWithinS: 40 };
}

/** 40 agents through a 1.6 m doorway in a wall, to goals 2 m apart on the other side. */
export function doorway40(): NavScenarioDef {
  const door = 1.6, halfLen = 10;
  const wallLen = halfLen - door / 2;
  const boxes = [-1, 1].map((s) => ({ id: `wall-${s < 0 ? 'south' : 'north'}`, center: [0, 1, s * (door / 2 + wallLen / 2)], size: [0.4, 2, wallLen] }));
  const chars = [];
  for (let k = 0; k < 40; k++) {
    const col = Math.floor(k / 8), row = k % 8;
    const goal: V3 = [3 + 2 * col, 0, -7 + 2 * row];
    chars.push(agent(`p-${pad(k)}`, [-3 - 1.2 * col, 0, -4.2 + 1.2 * row], [goal]));
  }
  return { name: 'doorway-40', environment: env({ ground: { min: [-12, -halfLen], max: [13, halfLen] }, boxes }), characters: chars, arriveWithinS: 120 };
}

/** Six agents whose goals all lie within a metre of each other. */
export function crowdedGoals(): NavScenarioDef {
  const chars = [];
  for (let k = 0; k < 6; k++) {
    const t = (k / 6) * 2 * Math.PI;
    chars.push(agent(`g-${k}`, [6 * Math.cos(t), 0, 6 * Math.sin(t)], [[0.5 * Math.cos(t + Math.PI), 0, 0.5 * Math.sin(t + Math.PI)]]));
  }
  return { name: 'crowded-goals', environment: env({ ground: { min: [-10, -10], max: [10, 10] } }), characters: chars, arriveWithinS: 30 };
}

/** n agents on a circle, each walking to the point opposite. */
export function circleSwap(n = 250, radius = 42): NavScenarioDef {
  const chars = [];
  for (let k = 0; k < n; k++) {
    const t = (k / n) * 2 * Math.PI;
    chars.push(agent(`c-${pad(k)}`, [radius * Math.cos(t), 0, radius * Math.sin(t)], [[-radius * Math.cos(t), 0, -radius * Math.sin(t)]]));
  }
  const e = radius + 3;
  return {
    name: `circle-swap-${n}`,
    environment: env({ ground: { min: [-e, -e], max: [e, e] }, build: { mode: 'tiled', cellSize: 0.2, tileSizeVoxels: 64 } }),
    characters: chars, arriveWithinS: 240,
  };
}
