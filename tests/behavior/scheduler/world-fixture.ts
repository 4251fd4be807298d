/**
 * The scheduler over the body tests' real world: each test character is registered with its
 * root position; `run` steps 60 Hz frames and lets the scheduler tick (every second frame),
 * which ticks the actors. Trees come from the scheduler test library plus the given ones.
 */
import { createScheduler, type Scheduler } from '../../../src/behavior/scheduler/index.ts';
import { createNodeRegistry, type BehaviorTreeDef, type TreeArgs } from '../../../src/behavior/tree/index.ts';
import { createTestWorld, type TestWorld } from '../body/world-fixture.ts';

export interface WorldCast {
  readonly tw: TestWorld;
  readonly scheduler: Scheduler;
  run(frames: number, each?: (frame: number) => void): void;
  /** Steps until `done` (checked every frame) or `max` frames; returns frames taken. */
  until(done: () => boolean, max: number, each?: (frame: number) => void): number;
}

export async function worldCast(library: Record<string, BehaviorTreeDef>, actors: Record<string, { at: [number, number, number]; personal?: string; args?: TreeArgs; tags?: string[] }>, seed = 5): Promise<WorldCast> {
  const places: Record<string, [number, number, number]> = {};
  for (const [id, a] of Object.entries(actors)) places[id] = a.at;
  const tw = await createTestWorld(places, seed);
  const scheduler = createScheduler({ registry: createNodeRegistry(), library, seed });
  for (const [id, a] of Object.entries(actors)) {
    const { body, actor } = tw.chars[id];
    scheduler.addActor({
      id, actor, tags: a.tags, position: () => Array.from(body.character.root.position),
      ...(a.personal !== undefined ? { personal: { tree: a.personal, args: a.args } } : {}),
    });
  }
  const run = (frames: number, each?: (frame: number) => void): void => {
    for (let f = 0; f < frames; f++) {
      tw.world.step(1);
      scheduler.afterFrame(tw.world.frame, tw.world.time);
      each?.(tw.world.frame);
    }
  };
  const until = (done: () => boolean, max: number, each?: (frame: number) => void): number => {
    let f = 0;
    while (f < max && !done()) { run(1, each); f++; }
    return f;
  };
  return { tw, scheduler, run, until };
}
