/**
 * A scripted Body, the test double of the behavior layer (in the manner of BehaviorTree.CPP's
 * test nodes): each capability finishes after a set number of updates with a set outcome,
 * takes a set number of updates to come to rest after a stop, and every call is recorded
 * with the update count it came at. It keeps the real Body's rules: sitting and navigating
 * exclude each other (`body/conflict`), an unscripted capability is `body/unknown-capability`.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { z } from '../../core/zod.ts';
import { BODY_CAPABILITIES, sayDuration, withNamedCapabilities, type Body, type BodyArgs, type BodyCore, type BodySpeech, type BodyState } from './body.ts';

/** How one capability behaves. */
export const ScriptedCapabilitySchema = z.strictObject({
  /** Updates after a start until it reports. */
  ticks: z.number().int().min(0).max(1_000_000).default(1),
  outcome: z.enum(['success', 'failure']).default('success'),
  /** Updates after a stop until it is at rest. */
  stopTicks: z.number().int().min(0).max(1_000_000).default(0),
});

/** The script: the character id, the update rate (for Say), and each capability's behaviour. */
export const BodyScriptSchema = z.strictObject({
  characterId: z.string().min(1).max(128).default('scripted'),
  /** Updates per simulated second: Say lasts duration * rate updates. Default 30. */
  rate: z.number().positive().max(1000).default(30),
  /** Capabilities by name; missing ones are unknown. Default: every built-in, 1 tick, success. */
  capabilities: z.record(z.string().min(1).max(128), ScriptedCapabilitySchema).optional(),
});
/** A body script as written (defaults optional). */
export type BodyScriptInput = z.input<typeof BodyScriptSchema>;

/** One recorded call. */
export interface BodyCall {
  /** Updates before the call. */
  readonly tick: number;
  readonly kind: 'start' | 'stop';
  readonly capability: string;
  readonly args: BodyArgs;
  /** The codes of the diagnostics it returned. */
  readonly refused: readonly string[];
}

/** The scripted body, with its record. */
export interface ScriptedBody extends Body {
  readonly calls: readonly BodyCall[];
  /** Updates so far. */
  readonly ticks: number;
}

interface Run { phase: 'idle' | 'active' | 'stopping'; left: number; outcome: 'success' | 'failure' }

/** Builds a scripted body. Bind-time: allocates. */
export function createScriptedBody(script: BodyScriptInput = {}): ScriptedBody {
  const s = BodyScriptSchema.parse(script);
  const caps = s.capabilities ?? Object.fromEntries(BODY_CAPABILITIES.map((n) => [n, ScriptedCapabilitySchema.parse({})]));
  const names = Object.keys(caps);
  const runs = new Map<string, Run>();
  const calls: BodyCall[] = [];
  const speech: BodySpeech[] = [];
  let ticks = 0;
  let sitting = false;
  const run = (name: string): Run => {
    let r = runs.get(name);
    if (r === undefined) { r = { phase: 'idle', left: 0, outcome: 'success' }; runs.set(name, r); }
    return r;
  };
  const record = (kind: 'start' | 'stop', capability: string, args: BodyArgs, out: Diagnostic[]): Diagnostic[] => {
    calls.push({ tick: ticks, kind, capability, args, refused: out.map((d) => d.code) });
    return out;
  };
  const path = (name: string) => ['characters', s.characterId, 'capabilities', name];
  const navigating = (): boolean => run('GoTo').phase === 'active' && run('GoTo').left > 0;

  const start = (name: string, args: BodyArgs = {}): Diagnostic[] => {
    if (!Object.hasOwn(caps, name)) return record('start', name, args, [diagnostic('body/unknown-capability', path(name), `"${s.characterId}" has no capability "${name}"`)]);
    if (name === 'GoTo' && sitting) return record('start', name, args, [diagnostic('body/conflict', path(name), 'cannot walk while seated; GoTo was refused')]);
    if (name === 'SitDown' && navigating()) return record('start', name, args, [diagnostic('body/conflict', path(name), 'cannot sit down while walking; SitDown was refused')]);
    const c = caps[name];
    const r = run(name);
    r.phase = 'active';
    r.outcome = c.outcome;
    r.left = name === 'Say' && typeof args.text === 'string'
      ? Math.round((typeof args.duration === 'number' ? args.duration : sayDuration(args.text)) * s.rate)
      : c.ticks;
    if (name === 'Say' && typeof args.text === 'string') speech.push({ time: ticks / s.rate, text: args.text, duration: r.left / s.rate });
    if (name === 'SitDown') sitting = true;
    if (name === 'StandUp' && sitting) {
      const sd = run('SitDown');
      if (sd.phase === 'active') { sd.phase = 'stopping'; sd.left = c.ticks; }
    }
    return record('start', name, args, []);
  };

  const stop = (name: string): Diagnostic[] => {
    if (!Object.hasOwn(caps, name)) return record('stop', name, {}, [diagnostic('body/unknown-capability', path(name), `"${s.characterId}" has no capability "${name}"`)]);
    if (name === 'SitDown' && sitting && Object.hasOwn(caps, 'StandUp')) {
      record('stop', name, {}, []);
      return start('StandUp', {});
    }
    const r = run(name);
    if (r.phase !== 'idle') { r.phase = 'stopping'; r.left = caps[name].stopTicks; }
    return record('stop', name, {}, []);
  };

  const state = (name: string): BodyState => {
    const r = runs.get(name);
    if (r === undefined || r.phase === 'idle') return 'idle';
    if (r.phase === 'stopping') return r.left > 0 ? 'stopping' : 'idle';
    return r.left > 0 ? 'running' : r.outcome;
  };

  const core: BodyCore = {
    characterId: s.characterId,
    capabilities: () => names,
    has: (name) => Object.hasOwn(caps, name),
    start,
    stop,
    state,
    isSitting: () => sitting,
    isNavigating: navigating,
    speech: () => speech,
    update() {
      ticks++;
      for (const [name, r] of runs) {
        if (r.left > 0) r.left--;
        if (r.phase === 'stopping' && r.left === 0) r.phase = 'idle';
        if (name === 'SitDown' && r.phase === 'active' && r.left === 0 && r.outcome === 'failure') sitting = false;
        if (name === 'StandUp' && r.phase === 'active' && r.left === 0 && r.outcome === 'success') sitting = false;
      }
    },
  };
  const body = withNamedCapabilities(core);
  return Object.defineProperties(body, {
    calls: { value: calls, enumerable: true },
    ticks: { get: () => ticks, enumerable: true },
  }) as ScriptedBody;
}
