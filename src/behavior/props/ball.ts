/**
 * The thrown ball (issue 6): a ballistic object with no physics engine. Its position after n
 * fixed steps is the closed form from + v t - g t^2 / 2 (t = n / rate), so it never drifts
 * and the hit frame follows from the ballistic math. Each step samples the path between the
 * previous and the new position (spaced at most a ball radius apart) against every
 * character's hit volume: a vertical capsule on the root's axis (schema.ts,
 * BallWorldOptionsSchema). The first sample within capsuleRadius + radius of a capsule's
 * segment (characters in id order, never the thrower) is the hit: the ball stops there and
 * the hit (actor, point = the ball's centre, impulse = mass x velocity at contact) goes to
 * every listener. A ball at the floor rests ('landed'); after maxSteps it is 'lost'.
 * `deliverHits` turns a hit into a scheduler message and a Body impulse.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { World } from '../../core/world/index.ts';
import type { Body } from '../body/index.ts';
import type { ArgValue } from '../tree/index.ts';
import { BallThrowSchema, BallWorldOptionsSchema, type BallThrowInput, type BallWorldOptions } from './schema.ts';

/** A ball in flight or at rest, plain data. */
export interface BallState {
  id: string;
  from: [number, number, number];
  velocity0: [number, number, number];
  mass: number;
  radius: number;
  thrower: string | null;
  /** Steps taken since the throw. */
  steps: number;
  position: [number, number, number];
  velocity: [number, number, number];
  state: 'flying' | 'hit' | 'landed' | 'lost';
}

/** A ball's hit on a character. */
export interface BallHit {
  readonly ball: string;
  readonly actor: string;
  /** The ball's step of the hit (1 = the first step after the throw) and the world frame. */
  readonly step: number;
  readonly frame: number;
  readonly point: [number, number, number];
  readonly impulse: [number, number, number];
}

/** The balls of one scene. */
export interface BallWorld {
  readonly balls: readonly BallState[];
  readonly hits: readonly BallHit[];
  ball(id: string): BallState | undefined;
  /** Throws a ball from a point (validated; a duplicate id is refused). */
  throwBall(input: BallThrowInput): Diagnostic[];
  /** One fixed step of every flying ball; call after each world step. */
  step(): void;
  /** Calls `listener` with each hit as it happens. */
  onHit(listener: (hit: BallHit) => void): void;
  snapshot(): { balls: BallState[]; hits: BallHit[] };
  restore(s: { balls: readonly BallState[]; hits: readonly BallHit[] }): void;
}

/** Distance from p to the segment from (x, y0, z) to (x, y1, z). */
function capsuleDistance(p: readonly number[], x: number, y0: number, y1: number, z: number): number {
  const y = p[1] < y0 ? y0 : p[1] > y1 ? y1 : p[1];
  return Math.hypot(p[0] - x, p[1] - y, p[2] - z);
}

/** Builds the balls of a scene over `world` (its characters are the targets). Bind-time. */
export function createBallWorld(world: World, options: Partial<BallWorldOptions> = {}): BallWorld {
  const o = BallWorldOptionsSchema.parse(options);
  const balls: BallState[] = [];
  const hits: BallHit[] = [];
  const listeners: ((hit: BallHit) => void)[] = [];
  const sample = [0, 0, 0];
  const at = (b: BallState, t: number, out: number[]): void => {
    out[0] = b.from[0] + b.velocity0[0] * t;
    out[1] = b.from[1] + b.velocity0[1] * t - 0.5 * o.gravity * t * t;
    out[2] = b.from[2] + b.velocity0[2] * t;
  };
  const setVelocity = (b: BallState, t: number): void => {
    b.velocity = [b.velocity0[0], b.velocity0[1] - o.gravity * t, b.velocity0[2]];
  };
  /** The first character whose capsule the point is in, or undefined. */
  const touching = (b: BallState, p: readonly number[]): string | undefined => {
    for (const c of world.characters) {
      if (c.id === b.thrower) continue;
      const r = c.root.position;
      const d = capsuleDistance(p, r[0], r[1] + o.capsuleRadius, r[1] + o.capsuleHeight - o.capsuleRadius, r[2]);
      if (d <= o.capsuleRadius + b.radius) return c.id;
    }
    return undefined;
  };
  const stepBall = (b: BallState): void => {
    const dt = 1 / o.rate, t0 = b.steps * dt;
    b.steps++;
    const t1 = b.steps * dt;
    at(b, t1, sample);
    const len = Math.hypot(sample[0] - b.position[0], sample[1] - b.position[1], sample[2] - b.position[2]);
    const k = Math.max(1, Math.ceil(len / b.radius));
    for (let i = 1; i <= k; i++) {
      const t = t0 + (t1 - t0) * (i / k);
      at(b, t, sample);
      const actor = touching(b, sample);
      if (actor !== undefined) {
        b.position = [sample[0], sample[1], sample[2]];
        setVelocity(b, t);
        b.state = 'hit';
        const hit: BallHit = { ball: b.id, actor, step: b.steps, frame: world.frame, point: [...b.position], impulse: [b.mass * b.velocity[0], b.mass * b.velocity[1], b.mass * b.velocity[2]] };
        hits.push(hit);
        for (const l of listeners) l(hit);
        return;
      }
      if (sample[1] - b.radius <= o.floor && b.velocity0[1] - o.gravity * t <= 0) {
        b.position = [sample[0], o.floor + b.radius, sample[2]];
        b.velocity = [0, 0, 0];
        b.state = 'landed';
        return;
      }
    }
    b.position = [sample[0], sample[1], sample[2]];
    setVelocity(b, t1);
    if (b.steps >= o.maxSteps) b.state = 'lost';
  };
  return {
    balls, hits,
    ball: (id) => balls.find((b) => b.id === id),
    throwBall(input) {
      const r = BallThrowSchema.safeParse(input);
      if (!r.success) return r.error.issues.map((i) => diagnostic('behavior/bad-argument', ['balls', ...i.path.map(String)], i.message));
      const d = r.data;
      if (balls.some((b) => b.id === d.id)) return [diagnostic('behavior/bad-argument', ['balls', d.id], `duplicate ball id "${d.id}"`)];
      if (d.thrower !== undefined && world.character(d.thrower) === undefined) return [diagnostic('behavior/unknown-actor', ['balls', d.id, 'thrower'], `no character "${d.thrower}"`)];
      balls.push({ id: d.id, from: [...d.from], velocity0: [...d.velocity], mass: d.mass, radius: d.radius, thrower: d.thrower ?? null, steps: 0, position: [...d.from], velocity: [...d.velocity], state: 'flying' });
      return [];
    },
    step() { for (const b of balls) if (b.state === 'flying') stepBall(b); },
    onHit(listener) { listeners.push(listener); },
    snapshot: () => ({ balls: structuredClone(balls), hits: structuredClone(hits) as BallHit[] }),
    restore(s) {
      balls.length = 0; hits.length = 0;
      for (const b of s.balls) balls.push(structuredClone(b));
      for (const h of s.hits) hits.push(structuredClone(h));
    },
  };
}

/** Where hits go: a scheduler-like message sink and the bodies by actor id. */
export interface HitTargets {
  readonly scheduler?: { message(name: string, data: { readonly [k: string]: ArgValue }): void };
  readonly bodies?: Readonly<Record<string, Body | undefined>>;
  /** The message name (default 'hit'). */
  readonly message?: string;
}

/**
 * Listens to `balls`: each hit becomes `scheduler.message('hit', { actor, point, impulse })`
 * (a message trigger starts an event from it) and `body.impulse(point, impulse)` on the hit
 * actor's Body (the physical reaction). Diagnostics from the impulse are collected in the
 * returned list.
 */
export function deliverHits(balls: BallWorld, targets: HitTargets): Diagnostic[] {
  const problems: Diagnostic[] = [];
  balls.onHit((hit) => {
    targets.scheduler?.message(targets.message ?? 'hit', { actor: hit.actor, point: [...hit.point], impulse: [...hit.impulse] });
    const body = targets.bodies?.[hit.actor];
    if (body !== undefined) problems.push(...body.impulse(hit.point, hit.impulse));
  });
  return problems;
}
