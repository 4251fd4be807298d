/**
 * A world of real characters for the Body and Actor tests: the standard registry (Rapier
 * included), the builtin clips on the reference humanoid, the default character type and
 * the simple navigator on a 20 m square of ground. `run` steps the world and ticks the
 * actors at 30 Hz (every second 60 Hz frame).
 */
import { readFileSync } from 'node:fs';
import { createBuiltinClips, sitGeometry } from '../../../src/assets/clips/index.ts';
import { createActor, createWorldBody, type Actor, type WorldBody } from '../../../src/behavior/body/index.ts';
import { createStandardRegistry, loadRapier, type RapierModule } from '../../../src/choreographers/index.ts';
import { CapabilityBindingsSchema } from '../../../src/core/character/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { createWorld, type World } from '../../../src/core/world/index.ts';

const defaultType = JSON.parse(readFileSync(new URL('../../../public/assets/character-types/default.json', import.meta.url), 'utf8')) as {
  id: string; capabilities: unknown;
};
const bindings = CapabilityBindingsSchema.parse(defaultType.capabilities);
const skeleton = createReferenceHumanoid();
/** Metres behind the standing root the seat point lies, and its height. */
export const SEAT = (() => { const g = sitGeometry(skeleton); return { back: -g.seatPoint[2], height: g.seatPoint[1] }; })();

let rapier: RapierModule | undefined;

/** One character of the test world. */
export interface TestCharacter {
  readonly body: WorldBody;
  readonly actor: Actor;
}

/** The test world. */
export interface TestWorld {
  readonly world: World;
  readonly chars: Readonly<Record<string, TestCharacter>>;
  /** Steps n frames of 60 Hz, ticking every actor after each second frame; calls `each` after every frame. */
  run(frames: number, each?: (frame: number) => void): void;
  /** Steps until `done` is true (checked every tick) or `maxFrames` have passed; returns the frames taken. */
  until(done: () => boolean, maxFrames: number): number;
}

/** Builds the test world with characters at the given places (heading 0: facing +Z); those in `withoutNav` get no navigation agent. */
export async function createTestWorld(places: Readonly<Record<string, readonly [number, number, number]>>, seed = 5, withoutNav: readonly string[] = []): Promise<TestWorld> {
  rapier ??= await loadRapier();
  const scene = {
    seed,
    environment: { navigator: 'simple', ground: { min: [-10, -10], max: [10, 10] } },
    characterTypes: [defaultType],
    characters: Object.entries(places).map(([id, position]) => ({ id, type: defaultType.id, position: [...position], heading: 0, ...(withoutNav.includes(id) ? {} : { nav: { goals: [] } }) })),
  };
  const world = createWorld(scene, { registry: createStandardRegistry({ rapier }), clips: createClipLibrary(createBuiltinClips(skeleton)), poseKernel: 'js' });
  const chars: Record<string, TestCharacter> = {};
  for (const id of Object.keys(places)) {
    const body = createWorldBody(world, id, bindings);
    chars[id] = { body, actor: createActor(body) };
  }
  const tick = (): void => { for (const id of Object.keys(chars)) chars[id].actor.tick({ time: world.time }); };
  const run = (frames: number, each?: (frame: number) => void): void => {
    for (let f = 0; f < frames; f++) {
      world.step(1);
      if (world.frame % 2 === 0) tick();
      each?.(world.frame);
    }
  };
  const until = (done: () => boolean, maxFrames: number): number => {
    let f = 0;
    while (f < maxFrames && !done()) { run(2); f += 2; }
    return f;
  };
  return { world, chars, run, until };
}
