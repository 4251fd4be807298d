/**
 * The Body of DESIGN.md section 7 (paper 5.1): a character's capabilities that return at
 * once. ReachFor, GazeAt, GoTo, Gesture, SitDown, StandUp, Face, Jump, Impulse and Say, each
 * started by name with its arguments and stopped by an empty target. Only sitting and
 * navigating exclude each other: such a request is refused with a `body/conflict` diagnostic
 * that is returned, never dropped. A capability the character type does not bind is
 * refused with `body/unknown-capability`.
 *
 * Two implementations: createWorldBody (world-body.ts: a world character's capability
 * bindings and its navigation agent) and createScriptedBody (scripted-body.ts: a test double
 * with tick counts and a call record). The Actor (actor.ts) runs either as tasks.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { z } from '../../core/zod.ts';

/** Argument values by name (a point is [x, y, z], world metres). */
export type BodyArgs = Readonly<Record<string, unknown>>;

/** A point: [x, y, z] in world metres. */
export type BodyPoint = readonly number[];

/**
 * How a capability stands: never started or at rest after a stop ('idle'), in progress,
 * finished (the task it serves may end; the effect may hold, as a gaze or a reach does),
 * or fading out after a stop ('stopping': a reach releasing, a weight falling).
 */
export type BodyState = 'idle' | 'running' | 'success' | 'failure' | 'stopping';

/** The capability names with a built-in meaning; any other name a binding gives runs through the bindings. */
export const BODY_CAPABILITIES = ['ReachFor', 'GazeAt', 'GoTo', 'Gesture', 'SitDown', 'StandUp', 'Face', 'Jump', 'Impulse', 'Say'] as const;
/** A built-in capability name. */
export type BodyCapability = (typeof BODY_CAPABILITIES)[number];

/** The argument whose absence (null) means "stop" for each built-in capability. */
export const STOP_ARG: Readonly<Record<string, string>> = {
  ReachFor: 'target', GazeAt: 'target', GoTo: 'target', Gesture: 'name', SitDown: 'seat', Face: 'target', Jump: 'target', Say: 'text',
};

/** Simulated seconds a line of speech lasts when the call gives no duration: 0.4 s plus 0.06 s a character, within [1, 10]. */
export function sayDuration(text: string): number {
  const d = 0.4 + 0.06 * text.length;
  return d < 1 ? 1 : d > 10 ? 10 : d;
}

/** One line said: when it started (simulated seconds), its text and how long it lasts. */
export interface BodySpeech {
  readonly time: number;
  readonly text: string;
  readonly duration: number;
}

/** A character's capabilities. Every call returns at once; problems come back as diagnostics (empty: accepted). */
export interface Body {
  readonly characterId: string;
  /** The capability names this body accepts. */
  capabilities(): readonly string[];
  has(capability: string): boolean;
  /** Starts a capability (replacing a running one of the same name). */
  start(capability: string, args?: BodyArgs): Diagnostic[];
  /** Stops a capability: its effect fades out ('stopping') and comes to rest ('idle'). */
  stop(capability: string): Diagnostic[];
  state(capability: string): BodyState;
  /** True from a SitDown until the StandUp that follows has finished. */
  isSitting(): boolean;
  /** True while the navigation agent walks toward a goal of GoTo. */
  isNavigating(): boolean;
  /** The lines said so far, oldest first. */
  speech(): readonly BodySpeech[];
  /**
   * Brings the states up to date. Call it after world frames (every frame, or every second
   * frame for 30 Hz behavior), before reading states.
   */
  update(): void;
  reachFor(target: BodyPoint | null): Diagnostic[];
  gazeAt(target: BodyPoint | null): Diagnostic[];
  goTo(target: BodyPoint | null): Diagnostic[];
  gesture(name: string | null): Diagnostic[];
  /** Sits on a seat point; null stands up (as standUp). */
  sitDown(seat: BodyPoint | null): Diagnostic[];
  standUp(): Diagnostic[];
  /** Turns the root toward a point (when neither walking nor seated); null stops turning. */
  face(target: BodyPoint | null): Diagnostic[];
  jump(target: BodyPoint | null): Diagnostic[];
  impulse(point: BodyPoint, impulse: BodyPoint): Diagnostic[];
  /** Says a line for `duration` simulated seconds (default sayDuration(text)); null stops. */
  say(text: string | null, duration?: number): Diagnostic[];
}

/** The part of a Body that the named capability methods are written over. */
export type BodyCore = Omit<Body, 'reachFor' | 'gazeAt' | 'goTo' | 'gesture' | 'sitDown' | 'standUp' | 'face' | 'jump' | 'impulse' | 'say'>;

const pointArg = (p: BodyPoint): number[] => [p[0], p[1], p[2]];

/** Adds the named capability methods to a core: each one is start or stop by name. Bind-time. */
export function withNamedCapabilities(core: BodyCore): Body {
  const point = (name: string, arg: string, p: BodyPoint | null): Diagnostic[] =>
    p === null ? core.stop(name) : core.start(name, { [arg]: pointArg(p) });
  return Object.assign(core, {
    reachFor: (t: BodyPoint | null) => point('ReachFor', 'target', t),
    gazeAt: (t: BodyPoint | null) => point('GazeAt', 'target', t),
    goTo: (t: BodyPoint | null) => point('GoTo', 'target', t),
    gesture: (name: string | null) => (name === null ? core.stop('Gesture') : core.start('Gesture', { name })),
    sitDown: (seat: BodyPoint | null) => (seat === null ? core.start('StandUp', {}) : core.start('SitDown', { seat: pointArg(seat) })),
    standUp: () => core.start('StandUp', {}),
    face: (t: BodyPoint | null) => point('Face', 'target', t),
    jump: (t: BodyPoint | null) => point('Jump', 'target', t),
    impulse: (p: BodyPoint, i: BodyPoint) => core.start('Impulse', { point: pointArg(p), impulse: pointArg(i) }),
    say: (text: string | null, duration?: number) =>
      text === null ? core.stop('Say') : core.start('Say', duration === undefined ? { text } : { text, duration }),
  });
}

/** Options of a world body, with their defaults. */
export const WorldBodyOptionsSchema = z.strictObject({
  /** Radians per second the root turns for Face. */
  faceTurnRate: z.number().finite().positive().max(50).default(3),
  /** Radians: Face succeeds within this of the target's direction. */
  faceTolerance: z.number().finite().positive().max(1).default(0.05),
  /** A parameter the start raised counts as fallen within this of its lower bound. */
  restEpsilon: z.number().finite().positive().max(0.5).default(0.005),
  /** Statuses of a report choreographer that mean its effect is still fading out after a stop. */
  fadingStatuses: z.array(z.string().min(1).max(64)).max(32).default(['releasing', 'tracking', 'playing', 'jumping', 'sittingDown', 'standingUp']),
});
/** Parsed world body options. */
export type WorldBodyOptions = z.infer<typeof WorldBodyOptionsSchema>;
