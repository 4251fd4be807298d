/**
 * The Body over a world character (DESIGN.md section 7). Capabilities the character type
 * binds (SitDown, StandUp, GazeAt, ReachFor, Gesture, Jump, Impulse, and any new binding) run
 * through the core CapabilityRunner; GoTo sets the character's navigation goals; Face turns
 * the root toward a point by a small heading change after each update (only while the
 * character neither walks nor sits: navigation's face-motion rule then keeps the heading);
 * Say lasts its duration in simulated time, and also starts a `Say` binding where the type
 * has one (a face or speech choreographer), so it runs and reports without one.
 *
 * Stopping: a binding's stop steps run, and the capability is 'stopping'. Once a frame has
 * passed and the report choreographer's status is no longer a fading one (the reach's
 * 'releasing' -> 'idle'), each parameter its start raised and its stop leaves alone is
 * lowered (ReachFor raises wr, its stop only sends `stop`); lowering it earlier would bypass
 * the choreographer mid-fade, which then stops updating and stays 'releasing'. When every
 * raised parameter has fallen to its lower bound, the capability is 'idle'. A binding with
 * no stop steps (Jump) runs to its end. SitDown is stopped by standing up.
 */
import { CapabilityRunner, type CapabilityBinding, type CapabilityBindings } from '../../core/character/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { headingInto } from '../../core/nav/index.ts';
import type { World, WorldCharacter } from '../../core/world/index.ts';
import { WorldBodyOptionsSchema, withNamedCapabilities, sayDuration, type Body, type BodyArgs, type BodyCore, type BodySpeech, type BodyState, type WorldBodyOptions } from './body.ts';

/** A world character's Body, with the runner it stands on. */
export interface WorldBody extends Body {
  readonly character: WorldCharacter;
  readonly runner: CapabilityRunner;
  /** Stops listening to the coordinator. */
  dispose(): void;
}

/** Per capability: its phase and the world frame of its last start or stop. */
interface Slot {
  phase: 'idle' | 'active' | 'stopping';
  frame: number;
  /** Set by update for Face and by stops of bindings that run to their end. */
  result: BodyState;
  /** True for a stopped binding with no stop steps: it runs to its end. */
  drain: boolean;
  /** True once the fallback lowering of a stop has run (after the report's fade). */
  lowered: boolean;
}

const isPoint = (v: unknown): v is number[] =>
  Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));

/** Parameters a binding's start raises. */
function raisedParams(b: CapabilityBinding): string[] {
  const out: string[] = [];
  for (const s of b.start) if ('raise' in s) out.push(s.raise);
  return out;
}

/** Raised parameters the binding's stop does not move itself. */
function fallbackLowers(b: CapabilityBinding): string[] {
  const moved = new Set<string>();
  for (const s of b.stop) {
    if ('raise' in s) moved.add(s.raise);
    else if ('lower' in s) moved.add(s.lower);
    else if ('set' in s) moved.add(s.set);
  }
  return raisedParams(b).filter((p) => !moved.has(p));
}

/** Wraps an angle into [-pi, pi). */
function wrap(a: number): number {
  return a >= Math.PI || a < -Math.PI ? a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI)) : a;
}

/**
 * Builds the Body of `characterId` in `world` over its type's capability bindings (parsed
 * with CapabilityBindingsSchema). Throws for an unknown character id (a programmer error).
 * Bind-time: allocates.
 */
export function createWorldBody(world: World, characterId: string, bindings: CapabilityBindings, options: Partial<WorldBodyOptions> = {}): WorldBody {
  const character = world.character(characterId);
  if (character === undefined) throw new Error(`[body] no character "${characterId}" in the world`);
  const opts = WorldBodyOptionsSchema.parse(options);
  const c = character.coordinator;
  const runner = new CapabilityRunner(c, bindings);
  const nav = world.navigation;
  const agent = nav?.layer !== undefined ? nav.agentOf(characterId) : -1;
  const fading = new Set(opts.fadingStatuses);
  const slots = new Map<string, Slot>();
  const slot = (name: string): Slot => {
    let s = slots.get(name);
    if (s === undefined) { s = { phase: 'idle', frame: -1, result: 'idle', drain: false, lowered: false }; slots.set(name, s); }
    return s;
  };
  const bound = (name: string): CapabilityBinding | undefined => (Object.hasOwn(bindings, name) ? bindings[name] : undefined);
  /** Per binding, bind-time: the parameters its start raises, and those its stop leaves to the fallback lowering. */
  const raised = new Map(Object.entries(bindings).map(([n, b]) => [n, raisedParams(b)] as const));
  const fallback = new Map(Object.entries(bindings).map(([n, b]) => [n, fallbackLowers(b)] as const));
  const names = [...Object.keys(bindings), ...(agent >= 0 ? ['GoTo'] : []), 'Face', ...(bound('Say') ? [] : ['Say'])];
  const has = (name: string): boolean => names.includes(name);
  const speech: BodySpeech[] = [];
  const face = new Float64Array(4); // [0..2] the Face target, [3] scratch heading
  let sayEnd = 0;
  let sitPhase: 'standing' | 'sitting' | 'standingUp' = 'standing';
  /** World frame of the last runner.start: runner.update must wait for a coordinator update after it. */
  let lastStartFrame = -1;
  let lastTime = world.time;

  const unknown = (name: string, why = ''): Diagnostic[] =>
    [diagnostic('body/unknown-capability', ['characters', characterId, 'capabilities', name], `"${characterId}" has no capability "${name}"${why}; it has ${names.join(', ')}`)];
  const conflict = (name: string, why: string): Diagnostic[] =>
    [diagnostic('body/conflict', ['characters', characterId, 'capabilities', name], `"${characterId}" cannot ${why}: sitting and navigating exclude each other; ${name} was refused`)];
  const badArg = (name: string, arg: string, what: string): Diagnostic[] =>
    [diagnostic('behavior/bad-argument', ['characters', characterId, 'capabilities', name, 'args', arg], `${name} needs ${arg} as ${what}`)];

  const navStatus = (): string => (agent >= 0 && nav?.layer ? nav.layer.status(agent) : 'idle');
  const isNavigating = (): boolean => {
    if (slot('GoTo').phase !== 'active') return false;
    const s = navStatus();
    return s === 'waiting' || s === 'moving' || s === 'link';
  };
  const isSitting = (): boolean => sitPhase !== 'standing';

  const runBinding = (name: string, args: BodyArgs): Diagnostic[] => {
    const problems = runner.start(name, args);
    // The runner refuses an unknown name or a bad argument before it starts anything.
    if (!problems.some((d) => d.code === 'capability/unknown' || d.code === 'capability/bad-argument')) {
      lastStartFrame = world.frame;
      const s = slot(name);
      s.phase = 'active'; s.frame = world.frame; s.result = 'running'; s.drain = false;
    }
    return problems;
  };

  const standUp = (): Diagnostic[] => {
    const problems = runBinding('StandUp', {});
    if (slot('StandUp').frame === world.frame && slot('StandUp').phase === 'active') {
      if (sitPhase === 'sitting') sitPhase = 'standingUp';
      const sd = slot('SitDown');
      if (sd.phase === 'active') { sd.phase = 'stopping'; sd.frame = world.frame; }
    }
    return problems;
  };

  const start = (name: string, args: BodyArgs = {}): Diagnostic[] => {
    if (name === 'GoTo') {
      if (agent < 0 || nav === undefined) return unknown(name, ' (no navigation agent)');
      if (!isPoint(args.target)) return badArg(name, 'target', 'a point');
      if (isSitting()) return conflict(name, 'walk while seated');
      nav.setGoals(characterId, [args.target]);
      const s = slot(name);
      s.phase = 'active'; s.frame = world.frame; s.result = 'running';
      return [];
    }
    if (name === 'Face') {
      if (!isPoint(args.target)) return badArg(name, 'target', 'a point');
      face[0] = args.target[0]; face[1] = args.target[1]; face[2] = args.target[2];
      const s = slot(name);
      s.phase = 'active'; s.frame = world.frame; s.result = 'running';
      return [];
    }
    if (name === 'Say') {
      const text = args.text, duration = args.duration ?? (typeof text === 'string' ? sayDuration(text) : 0);
      if (typeof text !== 'string') return badArg(name, 'text', 'a string');
      if (typeof duration !== 'number' || !Number.isFinite(duration) || duration < 0 || duration > 600) return badArg(name, 'duration', 'seconds in [0, 600]');
      speech.push({ time: world.time, text, duration });
      sayEnd = world.time + duration;
      const s = slot(name);
      s.phase = 'active'; s.frame = world.frame; s.result = 'running';
      return bound('Say') ? runBinding('Say', { text, duration }) : [];
    }
    if (bound(name) === undefined) return unknown(name);
    if (name === 'SitDown') {
      if (isNavigating()) return conflict(name, 'sit down while walking');
      const problems = runBinding(name, args);
      if (slot(name).frame === world.frame && slot(name).phase === 'active') sitPhase = 'sitting';
      return problems;
    }
    if (name === 'StandUp') return standUp();
    return runBinding(name, args);
  };

  const stop = (name: string): Diagnostic[] => {
    if (!has(name)) return unknown(name);
    const s = slot(name);
    if (name === 'GoTo' || name === 'Face' || name === 'Say' || name === 'StandUp') {
      if (name === 'GoTo' && s.phase === 'active') nav?.setGoals(characterId, []);
      s.phase = 'idle'; s.result = 'idle';
      return name === 'Say' && bound('Say') ? runner.stop('Say') : [];
    }
    if (name === 'SitDown') {
      if (isSitting()) return standUp();
      s.phase = 'idle'; s.result = 'idle';
      return runner.stop(name);
    }
    if (s.phase === 'idle') return [];
    const b = bindings[name];
    s.frame = world.frame;
    s.phase = 'stopping';
    if (b.stop.length === 0) { s.drain = true; return []; }
    s.drain = false;
    s.lowered = false;
    return runner.stop(name);
  };

  const lowOf = (p: string): number => {
    const i = c.plan.params.names.indexOf(p);
    return i < 0 ? 0 : c.plan.params.lo[i];
  };
  const fallen = (name: string): boolean => {
    const ps = raised.get(name) ?? [];
    for (let i = 0; i < ps.length; i++) if (c.getParam(ps[i]) > lowOf(ps[i]) + opts.restEpsilon) return false;
    return true;
  };
  /** True when a stopped binding has come to rest. */
  const atRest = (name: string, s: Slot): boolean => {
    if (world.frame <= s.frame) return false;
    const b = bindings[name];
    if (s.drain) {
      // Runs to its end; a bypassed report choreographer no longer shows (nor updates).
      if (runner.outcome(name) === 'running' && !(b.report !== undefined && c.isBypassed(b.report))) return false;
    } else {
      // A bypassed choreographer is not updated, so its status would stay where it was.
      if (b.report !== undefined && fading.has(c.status(b.report) ?? '') && !c.isBypassed(b.report)) return false;
      if (!s.lowered) {
        s.lowered = true;
        for (const p of fallback.get(name) ?? []) c.setParam(p, lowOf(p));
        return false;
      }
    }
    if (name === 'SitDown' && isSitting()) return false;
    return fallen(name);
  };

  const updateFace = (dt: number): void => {
    const s = slot('Face');
    if (s.phase !== 'active' || s.result !== 'running') return;
    if (isSitting() || isNavigating() || c.rootClaim.active) return; // the root belongs to someone else now
    const root = character.root;
    face[0] -= root.position[0]; face[2] -= root.position[2];
    headingInto(face, 0, face, 3);
    face[0] += root.position[0]; face[2] += root.position[2];
    const delta = wrap(face[3] - root.heading);
    if (Math.abs(delta) <= opts.faceTolerance) { s.result = 'success'; return; }
    const limit = opts.faceTurnRate * dt;
    root.heading = wrap(root.heading + (delta > limit ? limit : delta < -limit ? -limit : delta));
  };

  const core: BodyCore = {
    characterId,
    capabilities: () => names,
    has,
    start,
    stop,
    state(name) {
      const s = slots.get(name);
      if (s === undefined || s.phase === 'idle') return 'idle';
      if (s.phase === 'stopping') return 'stopping';
      if (name === 'GoTo') {
        const n = navStatus();
        return n === 'arrived' ? 'success' : n === 'failed' ? 'failure' : n === 'idle' ? 'idle' : 'running';
      }
      if (name === 'Face') return s.result;
      if (name === 'Say') return world.time >= sayEnd ? 'success' : 'running';
      if (world.frame <= s.frame) return 'running';
      const o = runner.outcome(name);
      return o === 'idle' ? 'idle' : o;
    },
    isSitting,
    isNavigating,
    speech: () => speech,
    update() {
      if (world.frame > lastStartFrame) runner.update();
      if (sitPhase === 'sitting' && world.frame > slot('SitDown').frame && runner.outcome('SitDown') === 'failure') sitPhase = 'standing';
      if (sitPhase === 'standingUp' && world.frame > slot('StandUp').frame) {
        const o = runner.outcome('StandUp');
        if (o === 'success' || o === 'failure') sitPhase = 'standing';
      }
      for (const [name, s] of slots) if (s.phase === 'stopping' && atRest(name, s)) { s.phase = 'idle'; s.result = 'idle'; }
      const dt = world.time - lastTime;
      lastTime = world.time;
      if (dt > 0) updateFace(dt);
    },
  };
  const body = withNamedCapabilities(core);
  return Object.assign(body, { character, runner, dispose: () => runner.dispose() });
}
