/**
 * A scene document running headless: the core world (poses and navigation at 60 Hz), a Body
 * and an Actor per character over its type's capability bindings, the props and thrown
 * balls, and the stage (scheduler, smart objects) ticking behavior at 30 Hz of simulated
 * time, with each character's personal tree and the document's triggers and throws. One
 * frame is: world step (navigation, coordinators), throws due, balls, props, then behavior
 * on even frames. Pages,
 * the scenario script and the workers' simulation all run this.
 */
import { createActor, createWorldBody, type Actor, type WorldBody } from '../../behavior/body/index.ts';
import { createBallWorld, createPropWorld, deliverHits, type BallWorld, type PropWorld } from '../../behavior/props/index.ts';
import type { EventDefInput } from '../../behavior/scheduler/index.ts';
import { createStage, type Stage } from '../../behavior/stage/index.ts';
import { createNodeRegistry, type NodeTypeRegistry, type TreeArgs, type TreeLibrary } from '../../behavior/tree/index.ts';
import { CapabilityBindingsSchema } from '../../core/character/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { createWorld, type World, type WorldEnv } from '../../core/world/index.ts';
import type { SceneDocument } from './schema.ts';
import { worldSceneOf } from './validate.ts';

/** What a simulation needs besides its document: the world's environment and the behavior node types. */
export interface SimulationEnv extends WorldEnv {
  /** Behavior tree node types (default: the standard library). */
  readonly nodes?: NodeTypeRegistry;
}

/** One character's behavior interfaces. */
export interface SimulationCharacter {
  readonly body: WorldBody;
  readonly actor: Actor;
}

/** A running scene. */
export interface SceneSimulation {
  readonly world: World;
  readonly stage: Stage;
  readonly props: PropWorld;
  readonly balls: BallWorld;
  readonly frame: number;
  readonly time: number;
  character(id: string): SimulationCharacter | undefined;
  /** Runs n frames of 1 / rate seconds. */
  step(nFrames?: number): void;
  /**
   * Starts an event: a document event by id, or a definition; `args` override its args and
   * `priority` its priority. Returns the event instance id (`${id}#n`).
   */
  startEvent(event: string | EventDefInput, args?: TreeArgs, options?: { readonly priority?: number }): string;
  /** A message for message triggers (seen on the next behavior tick). */
  message(name: string, data?: Parameters<Stage['scheduler']['message']>[1]): void;
  poseHash(): number;
  /** The stage's diagnostics and those of hits delivered to bodies. */
  diagnostics(): Diagnostic[];
  dispose(): void;
}

/**
 * Builds a simulation of a validated document (validateSceneDocument gives `scene` and
 * `library`) over a one-thread world, or over `world` when given (a split world of the
 * document's world section: runtime/workers). Throws for an unknown event id in startEvent
 * (a programmer error: the page lists the document's events). Bind-time: allocates.
 */
export function createSceneSimulation(doc: SceneDocument, library: TreeLibrary, env: SimulationEnv, prebuilt?: World): SceneSimulation {
  const world = prebuilt ?? createWorld(worldSceneOf(doc), env);
  const types = new Map(doc.characterTypes.map((t) => [t.id, t] as const));
  const chars = new Map<string, SimulationCharacter>();
  for (const c of doc.characters) {
    const bindings = CapabilityBindingsSchema.parse(types.get(c.type)?.capabilities ?? {});
    const body = createWorldBody(world, c.id, bindings);
    chars.set(c.id, { body, actor: createActor(body) });
  }
  const props = createPropWorld(world, doc.props);
  const balls = createBallWorld(world, { rate: world.rate });
  const stage = createStage({ registry: env.nodes ?? createNodeRegistry(), library, seed: doc.seed, objects: doc.smartObjects });
  const bodies = Object.fromEntries([...chars].map(([id, c]) => [id, c.body]));
  const hitProblems = deliverHits(balls, { scheduler: stage.scheduler, bodies });
  for (const c of doc.characters) {
    const sc = chars.get(c.id) as SimulationCharacter;
    const root = sc.body.character.root;
    stage.addActor({
      id: c.id, actor: sc.actor, tags: c.tags, position: () => [root.position[0], root.position[1], root.position[2]],
      ...(c.personal !== undefined ? { personal: { tree: c.personal.tree, args: c.personal.args as TreeArgs } } : {}),
    });
  }
  for (const t of doc.triggers) stage.scheduler.addTrigger(t);
  const events = new Map(doc.events.map((e) => [e.id, e] as const));
  const throws = [...doc.throws].sort((a, b) => a.at - b.at);
  let nextThrow = 0;
  return {
    world, stage, props, balls,
    get frame() { return world.frame; },
    get time() { return world.time; },
    character: (id) => chars.get(id),
    step(nFrames = 1) {
      for (let f = 0; f < nFrames; f++) {
        world.step(1);
        while (nextThrow < throws.length && throws[nextThrow].at <= world.time + 1e-9) hitProblems.push(...balls.throwBall(throws[nextThrow++].ball));
        balls.step();
        props.update();
        stage.afterFrame(world.frame, world.time);
      }
    },
    startEvent(event, args = {}, options = {}) {
      const def = typeof event === 'string' ? events.get(event) : event;
      if (def === undefined) throw new Error(`[simulation] no event "${String(event)}" in the scene`);
      return stage.scheduler.startEvent(options.priority === undefined ? def : { ...def, priority: options.priority }, args);
    },
    message: (name, data) => stage.scheduler.message(name, data),
    poseHash: () => world.poseHash(),
    diagnostics: () => [...stage.diagnostics(), ...hitProblems],
    dispose() {
      for (const c of chars.values()) c.body.dispose();
      world.dispose();
    },
  };
}
