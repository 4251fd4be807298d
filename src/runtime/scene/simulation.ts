/**
 * A scene document running headless: the core world (poses and navigation at 60 Hz), a Body
 * and an Actor per character over its type's capability bindings, the props and thrown
 * balls, and the stage (scheduler, smart objects) ticking behavior at 30 Hz of simulated
 * time, with each character's personal tree and the document's triggers and throws. One
 * frame is: world step (navigation, coordinators), throws due, balls, props, then behavior
 * on even frames. Pages,
 * the scenario script and the workers' simulation all run this.
 */
import { createActor, createWorldBody, type Actor, type BodyArgs, type TaskHandle, type WorldBody } from '../../behavior/body/index.ts';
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
  /** A character's Body and Actor calls, recorded for restore (calls made on `character(id)` directly are not). */
  bodyStart(character: string, capability: string, args?: BodyArgs): Diagnostic[];
  bodyStop(character: string, capability: string): Diagnostic[];
  actorStart(character: string, capability: string, args?: BodyArgs): TaskHandle;
  /** The inputs recorded so far. */
  inputs(): readonly SimulationInput[];
  /** Where the simulation is (plain data); restore goes back to it (see createSceneSimulation). */
  snapshot(): SimulationSnapshot;
  restore(snapshot: SimulationSnapshot): void;
  poseHash(): number;
  /** The stage's diagnostics and those of hits delivered to bodies. */
  diagnostics(): Diagnostic[];
  dispose(): void;
}

/** A recorded input: what came from outside between frames, at the frame count it came. */
export type SimulationInput =
  | { readonly frame: number; readonly kind: 'event'; readonly event: string | EventDefInput; readonly args: TreeArgs; readonly priority?: number }
  | { readonly frame: number; readonly kind: 'message'; readonly name: string; readonly data: Parameters<Stage['scheduler']['message']>[1] }
  | { readonly frame: number; readonly kind: 'bodyStart' | 'actorStart'; readonly character: string; readonly capability: string; readonly args: BodyArgs }
  | { readonly frame: number; readonly kind: 'bodyStop'; readonly character: string; readonly capability: string };

/** A simulation snapshot: plain data (the frame and how many inputs had come). */
export interface SimulationSnapshot { readonly kind: 'simulation'; readonly frame: number; readonly inputs: number }

/** The behavior side of a simulation, built over its world (again on restore). */
interface Parts {
  readonly chars: Map<string, SimulationCharacter>;
  readonly props: PropWorld;
  readonly balls: BallWorld;
  readonly stage: Stage;
  readonly hitProblems: Diagnostic[];
  nextThrow: number;
}

function buildParts(doc: SceneDocument, library: TreeLibrary, env: SimulationEnv, world: World): Parts {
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
  return { chars, props, balls, stage, hitProblems, nextThrow: 0 };
}

/**
 * Builds a simulation of a validated document (validateSceneDocument gives `scene` and
 * `library`) over a one-thread world, or over `world` when given (a split world of the
 * document's world section: runtime/workers). Throws for an unknown event id in startEvent
 * (a programmer error: the page lists the document's events). Bind-time: allocates.
 *
 * Snapshot and restore: the world's state (time, RNG streams, coordinators, navigation) is
 * plain data, but behavior trees hold running tasks, so a restore rebuilds behavior by
 * replay, as DESIGN.md section 8 allows: the world goes back to its start (restoreStart), the
 * behavior side is built anew, and the recorded inputs (events, messages, Body and Actor
 * calls made through this object) are applied again at their frames up to the snapshot's.
 * Exact, bit for bit; its cost is re-simulating that many frames.
 */
export function createSceneSimulation(doc: SceneDocument, library: TreeLibrary, env: SimulationEnv, prebuilt?: World): SceneSimulation {
  const world = prebuilt ?? createWorld(worldSceneOf(doc), env);
  let parts = buildParts(doc, library, env, world);
  const inputs: SimulationInput[] = [];
  const events = new Map(doc.events.map((e) => [e.id, e] as const));
  const throws = [...doc.throws].sort((a, b) => a.at - b.at);
  const character = (id: string): SimulationCharacter => {
    const c = parts.chars.get(id);
    if (c === undefined) throw new Error(`[simulation] no character "${id}" in the scene`);
    return c;
  };
  /** Applies an input (recording it unless replaying); returns what it returns. */
  const apply = (input: SimulationInput): unknown => {
    switch (input.kind) {
      case 'event': {
        const def = typeof input.event === 'string' ? events.get(input.event) : input.event;
        if (def === undefined) throw new Error(`[simulation] no event "${String(input.event)}" in the scene`);
        return parts.stage.scheduler.startEvent(input.priority === undefined ? def : { ...def, priority: input.priority }, input.args);
      }
      case 'message': parts.stage.scheduler.message(input.name, input.data); return undefined;
      case 'bodyStart': return character(input.character).body.start(input.capability, input.args);
      case 'bodyStop': return character(input.character).body.stop(input.capability);
      case 'actorStart': return character(input.character).actor.start(input.capability, input.args);
    }
  };
  const record = (input: SimulationInput): unknown => {
    const out = apply(input);
    inputs.push(input);
    return out;
  };
  const step = (nFrames: number): void => {
    const p = parts;
    for (let f = 0; f < nFrames; f++) {
      world.step(1);
      while (p.nextThrow < throws.length && throws[p.nextThrow].at <= world.time + 1e-9) p.hitProblems.push(...p.balls.throwBall(throws[p.nextThrow++].ball));
      p.balls.step();
      p.props.update();
      p.stage.afterFrame(world.frame, world.time);
    }
  };
  return {
    world,
    get stage() { return parts.stage; },
    get props() { return parts.props; },
    get balls() { return parts.balls; },
    get frame() { return world.frame; },
    get time() { return world.time; },
    character: (id) => parts.chars.get(id),
    step(nFrames = 1) { step(nFrames); },
    startEvent(event, args = {}, options = {}) {
      return record({ frame: world.frame, kind: 'event', event, args, ...(options.priority !== undefined ? { priority: options.priority } : {}) }) as string;
    },
    message: (name, data = {}) => { record({ frame: world.frame, kind: 'message', name, data }); },
    bodyStart: (id, capability, args = {}) => record({ frame: world.frame, kind: 'bodyStart', character: id, capability, args }) as Diagnostic[],
    bodyStop: (id, capability) => record({ frame: world.frame, kind: 'bodyStop', character: id, capability }) as Diagnostic[],
    actorStart: (id, capability, args = {}) => record({ frame: world.frame, kind: 'actorStart', character: id, capability, args }) as TaskHandle,
    inputs: () => inputs,
    snapshot: () => ({ kind: 'simulation', frame: world.frame, inputs: inputs.length }),
    restore(snap) {
      if (snap.inputs > inputs.length) throw new Error(`[simulation] the snapshot has ${snap.inputs} inputs; this simulation has recorded ${inputs.length}`);
      for (const c of parts.chars.values()) c.body.dispose();
      world.restoreStart();
      parts = buildParts(doc, library, env, world);
      inputs.length = snap.inputs;
      for (const input of inputs) {
        if (input.frame > world.frame) step(input.frame - world.frame);
        apply(input);
      }
      if (snap.frame > world.frame) step(snap.frame - world.frame);
    },
    poseHash: () => world.poseHash(),
    diagnostics: () => [...parts.stage.diagnostics(), ...parts.hitProblems],
    dispose() {
      for (const c of parts.chars.values()) c.body.dispose();
      world.dispose();
    },
  };
}
