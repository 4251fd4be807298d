/**
 * Hand-over of a held object (a phone): two actors, the giver (the object's holder) and the
 * receiver. Phases: approach (both walk to their spots, when given), align (both face each
 * other), exchange (the giver plays the `hand-over` gesture, the receiver `take`), report.
 * The holder changes to the receiver when `released()` first says so (the giver's `release`
 * clip event, where the host can see clip events) or else when the giver's gesture ends. A
 * failed step fails the hand-over and terminates the other actor's task; terminate()
 * terminates both and reports once they have ended. Ticked by the object world.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { Actor, TaskEnd, TaskHandle, TaskStatus } from '../body/index.ts';
import type { AffordanceHandle, ObjectWorld } from './object-world.ts';

/** Where the two stand and how the release is seen. */
export interface HandOverArgs {
  /** The giver's and the receiver's spots (skip walking when absent). */
  readonly giverAt?: readonly [number, number, number];
  readonly receiverAt?: readonly [number, number, number];
  /** The gesture clips (default 'hand-over' and 'take'). */
  readonly giveClip?: string;
  readonly takeClip?: string;
  /** True once the giver's release event has come (checked each tick while exchanging). */
  readonly released?: () => boolean;
}

type Phase = 'approach' | 'align' | 'exchange' | '';

/** Starts a hand-over of `objectId` from `giver` to `receiver`; refused unless the giver holds it. */
export function handOver(world: ObjectWorld, objectId: string, giver: Actor, receiver: Actor, args: HandOverArgs = {}): AffordanceHandle {
  const e = world.entry(objectId);
  const diagnostics: Diagnostic[] = [];
  const trace: string[] = [];
  let st: TaskStatus = 'running';
  let why: TaskEnd | undefined;
  let ending = false;
  let failing = false;
  let phase: Phase = '';
  let subs: TaskHandle[] = [];
  const who = giver.body.characterId, to = receiver.body.characterId;
  const h: AffordanceHandle = {
    id: world.nextId(), capability: `${objectId}.handOver`, args: { ...args }, diagnostics, objectId, affordance: 'handOver', trace,
    status: () => st, reason: () => why, terminating: () => ending, current: () => phase, seat: () => -1,
    terminate() {
      if (st !== 'running' || ending) return;
      ending = true;
      for (const s of subs) if (s.status() === 'running') s.terminate();
    },
  };
  const end = (status: 'success' | 'failure', r: TaskEnd): void => { st = status; why = r; ending = false; phase = ''; };
  if (e === undefined) { diagnostics.push(diagnostic('behavior/unknown-object', ['objects', objectId], `there is no object "${objectId}"`)); end('failure', 'refused'); return h; }
  if (e.holder !== who) {
    diagnostics.push(diagnostic('behavior/bad-argument', ['objects', objectId, 'holder'], `"${who}" cannot hand over "${objectId}": its holder is ${e.holder === null ? 'nobody' : `"${e.holder}"`}`));
    end('failure', 'refused');
    return h;
  }
  const giverPos = (): readonly number[] | undefined => args.giverAt;
  const receiverPos = (): readonly number[] | undefined => args.receiverAt;
  const enter = (p: Phase): void => {
    phase = p;
    trace.push(p);
    subs = [];
    if (p === 'approach') {
      if (args.giverAt !== undefined) subs.push(giver.start('GoTo', { target: [...args.giverAt] }));
      if (args.receiverAt !== undefined) subs.push(receiver.start('GoTo', { target: [...args.receiverAt] }));
    } else if (p === 'align') {
      const g = giverPos(), r = receiverPos();
      if (g !== undefined && r !== undefined) subs.push(giver.start('Face', { target: [...r] }), receiver.start('Face', { target: [...g] }));
    } else if (p === 'exchange') {
      subs.push(giver.start('Gesture', { name: args.giveClip ?? 'hand-over' }), receiver.start('Gesture', { name: args.takeClip ?? 'take' }));
    }
    for (const s of subs) diagnostics.push(...s.diagnostics);
  };
  const next: Record<Phase, Phase | 'report'> = { approach: 'align', align: 'exchange', exchange: 'report', '': 'report' };
  const advance = (): void => {
    const running = subs.some((s) => s.status() === 'running');
    if (ending) { if (!running) end('failure', failing ? 'failed' : 'terminated'); return; }
    if (phase === 'exchange' && e.holder === who && ((args.released?.() ?? false) || subs[0].status() === 'success')) e.holder = to;
    const failed = subs.some((s) => s.status() === 'failure');
    if (failed) {
      for (const s of subs) if (s.status() === 'running') s.terminate();
      if (!running) end('failure', 'failed');
      else { ending = true; failing = true; }
      return;
    }
    if (running) return;
    const n = next[phase];
    if (n === 'report') { end('success', 'done'); return; }
    enter(n);
  };
  enter('approach');
  world.addTask({ handle: h, advance });
  return h;
}

/** A flag raised by the first `clipEvent` broadcast named `event` (a giver's `release`); for HandOverArgs.released. */
export interface ClipEventWatch {
  seen(): boolean;
  /** Stops listening. */
  dispose(): void;
}

/** Listens to a coordinator's broadcasts (character.coordinator) for a clip event. Bind-time: allocates. */
export function watchClipEvent(
  source: { subscribe(listener: (message: { readonly type: string; readonly data?: unknown }) => void): () => void }, event: string,
): ClipEventWatch {
  let seen = false;
  const off = source.subscribe((m) => {
    if (m.type === 'clipEvent' && typeof m.data === 'object' && m.data !== null && (m.data as { event?: unknown }).event === event) seen = true;
  });
  return { seen: () => seen, dispose: off };
}
