/**
 * `npm run bench -- choreographers [--json] [--frames F] [--rounds R] [--sizes 150,1000]`:
 * the cost per character-frame of each choreographer, and of the default character type's
 * full graph (the paper's Figure 3 plus jump), at N = 150 and 1000 characters in one world
 * (WebAssembly kernel, the world's own arena).
 *
 * Each choreographer runs in the smallest graph that exercises it, kept busy the whole time:
 * locomotion walks a circle; gesture, sit and jump repeat their motion; gaze and reach follow
 * moving targets over an idle clip (reach-far: a target out of range, the CCD's worst case);
 * the ragdoll takes a push every 2 s. For a transformer the
 * row's usPerChar is its graph's cost minus the cost of the same graph without it (the
 * `idle` row), and graphUsPerChar is the whole. Each size is timed in R rounds of F frames
 * after a warm-up; the fastest round is kept (interference only ever adds time).
 */
import { performance } from 'node:perf_hooks';
import { createBuiltinClips } from '../src/assets/clips/index.ts';
import { createStandardRegistry } from '../src/choreographers/index.ts';
import { loadRapier } from '../src/choreographers/physical-reaction/index.ts';
import { createClipLibrary } from '../src/core/clip/index.ts';
import type { PoseGraphDef } from '../src/core/posegraph/index.ts';
import { createReferenceHumanoid } from '../src/core/skeleton/index.ts';
import { createWorld, type World, type WorldCharacter } from '../src/core/world/index.ts';
import defaultType from '../public/assets/character-types/default.json' with { type: 'json' };
import { option } from './util.ts';

const DT = 1 / 60;

/** One bench case: a graph and what keeps its choreographer busy. */
interface Case {
  readonly name: string;
  /** The graph, or 'default' for the default character type's. */
  readonly graph: PoseGraphDef | 'default';
  /** Subtract the idle row (a transformer over an idle clip). */
  readonly overIdle: boolean;
  /** Called before each frame for character i (frame counts from 0). */
  drive(c: WorldCharacter, i: number, frame: number): void;
}

function single(id: string, type: string, params: Record<string, unknown> = {}): PoseGraphDef {
  return {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [{ id, type: 'choreographer', choreographer: type, params }, { id: 'output', type: 'output' }],
    edges: [{ from: id, to: 'output' }],
  };
}

function overIdle(id: string, type: string, params: Record<string, unknown> = {}): PoseGraphDef {
  return {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [
      { id: 'idle', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'idle', randomPhase: true } },
      { id, type: 'choreographer', choreographer: type, params },
      { id: 'output', type: 'output' },
    ],
    edges: [{ from: 'idle', to: id }, { from: id, to: 'output' }],
  };
}

/** Walks character i's root on a circle of radius 2.5 m at 1.2 m/s (phase by i). */
function walkCircle(c: WorldCharacter, i: number, frame: number): void {
  const r = 2.5, v = 1.2, w = v / r;
  const a = w * frame * DT + i * 0.37;
  const cx = (i % 40) * 8, cz = Math.floor(i / 40) * 8;
  const root = c.root;
  root.position[0] = cx + r * Math.cos(a); root.position[2] = cz + r * Math.sin(a);
  root.velocity[0] = -v * Math.sin(a); root.velocity[2] = v * Math.cos(a);
  root.heading = Math.atan2(root.velocity[0], root.velocity[2]);
  root.angularVelocity = -w;
}

/** A world point around character i's position. */
function around(c: WorldCharacter, dx: number, y: number, dz: number): number[] {
  return [c.root.position[0] + dx, c.root.position[1] + y, c.root.position[2] + dz];
}

const CASES: readonly Case[] = [
  { name: 'idle', graph: single('idle', 'clipPlayer', { clip: 'idle', randomPhase: true }), overIdle: false, drive() {} },
  { name: 'locomotion', graph: single('locomotion', 'locomotion'), overIdle: false, drive: walkCircle },
  {
    name: 'gesture', graph: single('gesture', 'gesture'), overIdle: false,
    drive(c, i, f) { if ((f + i * 7) % 150 === 0) c.coordinator.send('gesture', { type: 'play', data: { clip: (i & 1) === 0 ? 'wave' : 'beat-chop' } }); },
  },
  {
    name: 'sit', graph: single('sit', 'sit'), overIdle: false,
    drive(c, i, f) {
      const k = (f + i * 11) % 360;
      if (k === 0) c.coordinator.send('sit', { type: 'sitDown', data: { seat: around(c, 0, 0.45, -0.45) } });
      if (k === 240) c.coordinator.send('sit', { type: 'standUp', data: {} });
    },
  },
  {
    name: 'jump', graph: single('jump', 'jump'), overIdle: false,
    drive(c, i, f) { if ((f + i * 5) % 150 === 0) c.coordinator.send('jump', { type: 'jump', data: { target: around(c, 0, 0, 1.2) } }); },
  },
  {
    name: 'face', graph: single('face', 'face'), overIdle: false,
    drive(c, i, f) { if ((f + i * 3) % 180 === 0) c.coordinator.send('face', { type: 'speak', data: { duration: 2 } }); },
  },
  {
    name: 'gaze', graph: overIdle('gaze', 'gaze'), overIdle: true,
    drive(c, i, f) {
      if ((f + i) % 15 !== 0) return;
      const a = 0.8 * f * DT + i;
      c.coordinator.send('gaze', { type: 'gazeAt', data: { target: around(c, 2 * Math.sin(a), 1.5 + 0.3 * Math.sin(2 * a), 2 * Math.cos(a)) } });
    },
  },
  {
    name: 'reach', graph: overIdle('reach', 'reach'), overIdle: true,
    drive(c, i, f) {
      if ((f + i * 13) % 60 !== 0) return;
      const k = Math.floor((f + i * 13) / 60) % 3;
      c.coordinator.send('reach', { type: 'reachFor', data: { target: around(c, -0.25 - 0.1 * k, 1.0 + 0.15 * k, 0.35) } });
    },
  },
  {
    name: 'reach-far', graph: overIdle('reach', 'reach'), overIdle: true,
    drive(c, i, f) { if (f === 0) c.coordinator.send('reach', { type: 'reachFor', data: { target: around(c, -0.5, 1.2, 3) } }); },
  },
  {
    name: 'physicalReaction', graph: overIdle('ragdoll', 'physicalReaction'), overIdle: true,
    drive(c, i, f) {
      if ((f + i * 17) % 120 !== 0) return;
      c.coordinator.send('ragdoll', { type: 'impulse', data: { point: around(c, 0, 1.3, 0.1), impulse: [0, 0, -50] } });
    },
  },
  {
    name: 'full', graph: 'default', overIdle: false,
    drive(c, i, f) {
      walkCircle(c, i, f);
      const co = c.coordinator;
      if (f === 0) { co.setParamNow('wz', 0.999); co.setParamNow('wr', 0.999); co.setParamNow('wg', 0.5); }
      if ((f + i) % 15 === 0) co.send('gaze', { type: 'gazeAt', data: { target: around(c, 1.5, 1.6, 1.5) } });
      if ((f + i) % 30 === 0) {
        // 0.45 m ahead and 0.3 m to the right of the walking character, at chest height.
        const s = Math.sin(c.root.heading), k = Math.cos(c.root.heading);
        co.send('reach', { type: 'reachFor', data: { target: around(c, 0.45 * s - 0.3 * k, 1.15, 0.45 * k + 0.3 * s) } });
      }
      if ((f + i * 7) % 300 === 0) co.send('gesture', { type: 'play', data: { clip: 'wave' } });
    },
  },
];

function buildWorld(c: Case, n: number, registry: ReturnType<typeof createStandardRegistry>, clips: ReturnType<typeof createClipLibrary>): World {
  const type = c.graph === 'default' ? defaultType : { id: 'bench', skeleton: { builtin: 'referenceHumanoid' }, posegraph: c.graph };
  return createWorld({
    seed: 3,
    characterTypes: [type],
    characters: Array.from({ length: n }, (_, i) => ({ id: `c${String(i).padStart(5, '0')}`, type: type.id, position: [(i % 40) * 8, 0, Math.floor(i / 40) * 8] })),
  }, { registry, clips, poseKernel: 'wasm' });
}

/** Microseconds per frame: the fastest of `rounds` runs of `frames` frames, after a warm-up. */
function timeWorld(world: World, c: Case, frames: number, rounds: number): number {
  let f = 0;
  const frame = (): void => {
    for (let i = 0; i < world.characters.length; i++) c.drive(world.characters[i], i, f);
    world.step(1);
    f++;
  };
  for (let k = 0; k < 60; k++) frame();
  let best = Infinity;
  for (let r = 0; r < rounds; r++) {
    (globalThis as { gc?: () => void }).gc?.();
    const t0 = performance.now();
    for (let k = 0; k < frames; k++) frame();
    best = Math.min(best, ((performance.now() - t0) * 1000) / frames);
  }
  return best;
}

/** Runs the benchmark; prints a table and, with --json, one JSON line. */
export async function run(args: string[]): Promise<void> {
  const json = args.includes('--json');
  const frames = Number(option(args, '--frames', '60'));
  const rounds = Number(option(args, '--rounds', '3'));
  const sizes = option(args, '--sizes', '150,1000').split(',').map(Number);
  const rapier = await loadRapier();
  const registry = createStandardRegistry({ rapier });
  const skeleton = createReferenceHumanoid();
  const clips = createClipLibrary(createBuiltinClips(skeleton));
  const rows: { name: string; n: number; usPerChar: number; graphUsPerChar: number }[] = [];
  console.log('choreographer      n     us/char  graph us/char');
  for (const n of sizes) {
    let idleUs = 0;
    for (const c of CASES) {
      const world = buildWorld(c, n, registry, clips);
      const us = timeWorld(world, c, frames, rounds) / n;
      world.dispose();
      if (c.name === 'idle') idleUs = us;
      const row = { name: c.name, n, usPerChar: c.overIdle ? Math.max(0, us - idleUs) : us, graphUsPerChar: us };
      rows.push(row);
      console.log(`${c.name.padEnd(17)} ${String(n).padStart(5)} ${row.usPerChar.toFixed(2).padStart(10)} ${us.toFixed(2).padStart(14)}`);
    }
  }
  if (json) console.log(JSON.stringify({ bench: 'choreographers', rows }));
}
