/**
 * The choreographers demo without the page: one character of the default character type
 * (the paper's Figure 3 graph plus jump) in a world, and a director that scripts it, as a
 * behavior tree will later: it walks the root in a circle, waves now and then, gazes at a
 * moving target and reaches for another, and sits, stands, jumps and takes a push on
 * request. `solo` runs one choreographer alone (standing still unless it is locomotion);
 * `three` is meant for the three.js adapter character type (public/assets/character-types/
 * three-adapter.json): its mixer idles while it gazes, reaches through CCDIKSolver and waves.
 * DOM-free, so the same script runs in the page and in Node tests.
 */
import { CapabilityBindingsSchema, CapabilityRunner } from '../../core/character/index.ts';
import type { ClipLibrary } from '../../core/clip/index.ts';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { WorldSceneInput } from '../../core/scene/index.ts';
import { createWorld, type World, type WorldCharacter } from '../../core/world/index.ts';

/** Which choreographers the script exercises. */
export const DEMO_SOLOS = ['full', 'locomotion', 'gesture', 'gaze', 'reach', 'sit', 'ragdoll', 'jump', 'three'] as const;
export type DemoSolo = (typeof DEMO_SOLOS)[number];

/** What the page's buttons ask for. */
export type DemoAction = 'sit' | 'stand' | 'push' | 'jump' | 'wave';

/** A character type document (the JSON in public/assets/character-types). */
export interface CharacterTypeDoc {
  readonly id: string;
  readonly skeleton: { readonly builtin: 'referenceHumanoid'; readonly height?: number };
  readonly posegraph: unknown;
  readonly capabilities?: unknown;
}

/** Options for {@link createChoreoDirector}. */
export interface ChoreoDirectorOptions {
  readonly registry: PoseNodeRegistry;
  readonly clips: ClipLibrary;
  readonly characterType: CharacterTypeDoc;
  readonly solo?: DemoSolo;
  /** Where a seat goes relative to the standing root: metres behind it and the seat height. */
  readonly seat: { readonly back: number; readonly height: number };
  readonly poseKernel?: 'wasm' | 'js';
}

/** The scripted demo. */
export interface ChoreoDirector {
  readonly world: World;
  readonly character: WorldCharacter;
  readonly runner: CapabilityRunner;
  readonly solo: DemoSolo;
  /** The moving gaze target and the reach target (world points), and the seat point while one is placed. */
  readonly gazeTarget: Float64Array;
  readonly reachTarget: Float64Array;
  readonly seat: Float64Array | null;
  /** Advances the script and the world by n 60 Hz frames. */
  step(n?: number): void;
  act(action: DemoAction): void;
}

const WALK_SPEED = 1.2;
const CIRCLE_RADIUS = 2.5;
const DT = 1 / 60;

/** Builds the demo world and its director. Bind-time: allocates. */
export function createChoreoDirector(options: ChoreoDirectorOptions): ChoreoDirector {
  const solo = options.solo ?? 'full';
  const scene: WorldSceneInput = {
    seed: 7,
    characterTypes: [options.characterType as WorldSceneInput['characterTypes'][number]],
    characters: [{ id: 'ada', type: options.characterType.id, position: [CIRCLE_RADIUS, 0, 0], heading: 0 }],
  };
  const world = createWorld(scene, { registry: options.registry, clips: options.clips, poseKernel: options.poseKernel });
  const character = world.characters[0];
  const bindings = CapabilityBindingsSchema.parse(options.characterType.capabilities ?? {});
  const runner = new CapabilityRunner(character.coordinator, bindings);
  const gazeTarget = new Float64Array([0, 1.6, 0]);
  const reachTarget = new Float64Array(3);
  const root = character.root;
  const walks = solo === 'full' || solo === 'locomotion';
  let speed = 0;
  let walking = walks;
  let seat: Float64Array | null = null;
  let frame = 0;

  const start = (name: string, args: Record<string, unknown> = {}): void => {
    const problems = runner.start(name, args);
    if (problems.length > 0) console.warn(`[demo] ${name}: ${problems.map((d) => d.message).join('; ')}`);
  };

  /** The root walks forward at `speed`, turning left onto a circle of CIRCLE_RADIUS. */
  const driveRoot = (): void => {
    if (character.coordinator.rootClaim.active) {
      speed = Math.hypot(root.velocity[0], root.velocity[2]); // sit or jump drives the root this frame
      return;
    }
    const want = walking && seat === null ? WALK_SPEED : 0;
    speed += Math.max(-1.5 * DT, Math.min(1.5 * DT, want - speed)); // 1.5 m/s^2 either way
    const omega = speed / CIRCLE_RADIUS;
    root.heading += omega * DT;
    root.angularVelocity = omega;
    const sx = Math.sin(root.heading), cz = Math.cos(root.heading);
    root.velocity[0] = speed * sx; root.velocity[1] = 0; root.velocity[2] = speed * cz;
    root.position[0] += root.velocity[0] * DT;
    root.position[2] += root.velocity[2] * DT;
  };

  /** Targets: the gaze target sweeps in front of the camera's side; the reach target sits ahead and to the right. */
  const moveTargets = (t: number): void => {
    // Sweeps from side to side 1.6 m on the world's +Z side of the character (behind it, part of each lap).
    gazeTarget[0] = root.position[0] + 1.4 * Math.sin(0.7 * t);
    gazeTarget[1] = 1.5 + 0.25 * Math.sin(1.1 * t);
    gazeTarget[2] = root.position[2] + 1.6;
    const h = root.heading, s = Math.sin(h), c = Math.cos(h);
    // 0.45 m ahead, 0.3 m to the right (-X is the character's right), at chest height.
    const fx = 0.45, rx = -0.3;
    reachTarget[0] = root.position[0] + fx * s + rx * c;
    reachTarget[1] = root.position[1] + 1.15;
    reachTarget[2] = root.position[2] + fx * c - rx * s;
  };

  const script = (): void => {
    const t = frame * DT;
    moveTargets(t);
    const every = (period: number, offset: number): boolean => frame >= offset * 60 && (frame - offset * 60) % (period * 60) === 0;
    const all = solo === 'full' || solo === 'three';
    if ((all || solo === 'gaze') && every(0.25, 0.2)) start('GazeAt', { target: Array.from(gazeTarget) });
    if ((all || solo === 'reach') && every(0.25, 0.3)) start('ReachFor', { target: Array.from(reachTarget) });
    if ((all || solo === 'gesture') && every(5, 0.5)) start('Gesture', { name: solo === 'three' ? 'nod' : 'wave' });
    if (solo === 'sit' && frame === 30) act('sit');
    if (solo === 'sit' && frame === 300) act('stand');
    if (solo === 'ragdoll' && frame === 60) act('push');
    if (solo === 'jump' && frame === 30) act('jump');
  };

  const act = (action: DemoAction): void => {
    const h = root.heading, s = Math.sin(h), c = Math.cos(h);
    if (action === 'sit') {
      walking = false;
      const back = options.seat.back;
      seat = new Float64Array([root.position[0] - back * s, options.seat.height, root.position[2] - back * c]);
      start('SitDown', { seat: Array.from(seat) });
    } else if (action === 'stand') {
      start('StandUp');
      walking = walks;
      seat = null;
    } else if (action === 'push') {
      // A shove at the chest from the front, 60 N s backward.
      const p = [root.position[0] + 0.1 * s, root.position[1] + 1.3, root.position[2] + 0.1 * c];
      start('Impulse', { point: p, impulse: [-60 * s, 0, -60 * c] });
    } else if (action === 'jump') {
      start('Jump', { target: [root.position[0] + 1.5 * s, root.position[1], root.position[2] + 1.5 * c] });
    } else {
      start('Gesture', { name: 'wave' });
    }
  };

  return {
    world, character, runner, solo, gazeTarget, reachTarget,
    get seat() { return seat; },
    step(n = 1) {
      for (let i = 0; i < n; i++) {
        script();
        driveRoot();
        world.step(1);
        runner.update();
        frame++;
      }
    },
    act,
  };
}
