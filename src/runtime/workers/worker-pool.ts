/**
 * The pose worker pool: starts the workers, hands operations over through the control words
 * and waits for them (Atomics, never spinning), and brings a lost worker back. A worker is
 * lost when it exits or does not finish an operation within the timeout; it is then
 * restarted from its init message with the pool's last checkpoint of its characters (or
 * from its start, frame 0) and replayed through the frames since with the same inputs,
 * logged here (its commands and the roots it was given), which gives the same state bit for
 * bit. All of it runs synchronously, so the world's step goes on as if nothing happened.
 * Checkpoints (every `checkpointEvery` frames) bound the log: each worker posts a structured
 * clone of its snapshot, which arrives when this thread next runs its event loop; only then
 * is the log cut back to the frames after it.
 */
import type { WorldSnapshot } from '../../core/world/index.ts';
import { ByteChannel } from './channel.ts';
import {
  CONTROL_WORDS, DONE, FAILED, GENERATION, GO, OP, OP_CHECKPOINT, OP_CRASH, OP_FRAME, OP_RESET, OP_RESTORE, OP_SNAPSHOT, OP_STOP, READY,
  CHANNEL_BYTES, SNAPSHOT_BYTES_PER_CHARACTER, SPARE_GO, SPARE_READY,
  type FrameChanges, type PoseCommand, type PoseSpareInit, type PoseWorkerHello, type PoseWorkerInit, type SpareActivation,
} from './protocol.ts';
import type { CharacterState } from './shared-state.ts';

/** A started pose worker, as the pool sees it. */
export interface PoseWorkerHandle {
  post(message: PoseWorkerInit | PoseSpareInit): void;
  onMessage(listener: (data: unknown) => void): void;
  /** Called when the worker errs or exits. */
  onExit(listener: (why: string) => void): void;
  terminate(): void;
}

/** Starts one pose worker (Node: spawn-node.ts; browser: runtime/embed/spawn-browser.ts). */
export type SpawnPoseWorker = () => PoseWorkerHandle;

interface LogEntry { readonly frame: number; readonly ops: readonly PoseCommand[]; readonly roots: Float64Array }

/** One worker of the pool. */
export interface PoolMember {
  handle: PoseWorkerHandle;
  readonly init: PoseWorkerInit;
  readonly command: ByteChannel;
  readonly reply: ByteChannel;
  /** Commands for its characters' coordinators, queued for the next frame. */
  readonly ops: PoseCommand[];
  /** Global indices of its characters. */
  readonly chars: readonly number[];
  exited: string | null;
  log: LogEntry[];
  checkpoint: WorldSnapshot | null;
}

/** Pool options. */
export interface PoolOptions {
  readonly spawn: SpawnPoseWorker;
  /** How long an operation may take before its worker counts as lost, ms. */
  readonly timeoutMs: number;
  /** Frames between checkpoints (0: none; a lost worker then replays from frame 0). */
  readonly checkpointEvery: number;
  /** Told of each recovery. */
  readonly onRecover?: (worker: number, why: string) => void;
}

/** Keeps a worker's checkpoint and cuts its log back to the frames after it. */
function keepCheckpoint(m: PoolMember, frame: number, snapshot: WorldSnapshot): void {
  if (m.checkpoint !== null && m.checkpoint.frame >= frame) return;
  m.checkpoint = snapshot;
  m.log = m.log.filter((e) => e.frame >= frame);
}

/** The spare worker and which member it has become (-1: still spare). */
interface Spare { readonly handle: PoseWorkerHandle; role: number }

/** The pool. */
export class PoseWorkerPool {
  /** Workers brought back so far. */
  recoveries = 0;
  private spare: Spare | null = null;
  private readonly spareInit: PoseSpareInit;

  private constructor(
    private readonly ctrl: Int32Array, readonly members: PoolMember[], private readonly states: readonly CharacterState[],
    private readonly options: PoolOptions,
  ) {
    const first = members[0].init;
    const most = Math.max(...members.map((m) => m.chars.length));
    const bytes = CHANNEL_BYTES + SNAPSHOT_BYTES_PER_CHARACTER * most;
    this.spareInit = {
      kind: 'spare', control: first.control, spareBase: CONTROL_WORDS * members.length, state: first.state,
      activation: { buffer: new SharedArrayBuffer(bytes), offset: 0, bytes },
      members: members.map((m) => ({ command: m.init.command, reply: m.init.reply })),
      ...(first.poseKernel !== undefined ? { poseKernel: first.poseKernel } : {}),
    };
    this.startSpare();
  }

  /** Starts a spare worker; it says SPARE_READY once loaded (see protocol.ts). */
  private startSpare(): void {
    // SPARE_GO only ever counts up: a spare waits for it to move on from what it saw when ready
    Atomics.store(this.ctrl, this.spareInit.spareBase + SPARE_READY, 0);
    const handle = this.options.spawn();
    const spare: Spare = { handle, role: -1 };
    handle.onMessage((data) => {
      const msg = data as PoseWorkerHello;
      const m = this.members[spare.role];
      if (msg.kind === 'checkpoint' && m !== undefined && m.handle === handle) keepCheckpoint(m, msg.frame, msg.snapshot);
    });
    handle.onExit((why) => { const m = this.members[spare.role]; if (m !== undefined && m.handle === handle) m.exited = why; });
    handle.post(this.spareInit);
    this.spare = spare;
  }

  /** Starts every worker; resolves with the pool and each worker's first statuses. */
  static async start(inits: readonly PoseWorkerInit[], chars: readonly (readonly number[])[], states: readonly CharacterState[], options: PoolOptions): Promise<{ pool: PoseWorkerPool; hellos: FrameChanges[] }> {
    const members: PoolMember[] = [];
    const ready: Promise<FrameChanges>[] = inits.map((init, w) => {
      const handle = options.spawn();
      const member: PoolMember = {
        handle, init, ops: [], chars: chars[w], exited: null, log: [], checkpoint: null,
        command: new ByteChannel(init.command.buffer, init.command.offset, init.command.bytes),
        reply: new ByteChannel(init.reply.buffer, init.reply.offset, init.reply.bytes),
      };
      members.push(member);
      const started = new Promise<FrameChanges>((resolve, reject) => {
        handle.onMessage((data) => {
          const hello = data as PoseWorkerHello;
          if (hello.kind === 'ready') resolve(hello.changes);
          else if (hello.kind === 'failed') reject(new Error(`[workers] pose worker ${w} failed to start: ${hello.message}`));
          else if (member.handle === handle) keepCheckpoint(member, hello.frame, hello.snapshot);
        });
        handle.onExit((why) => { if (member.handle === handle) member.exited = why; reject(new Error(`[workers] pose worker ${w} stopped: ${why}`)); });
      });
      handle.post(init);
      return started;
    });
    try {
      const hellos = await Promise.all(ready);
      return { pool: new PoseWorkerPool(new Int32Array(inits[0].control), members, states, options), hellos };
    } catch (e) {
      for (const m of members) m.handle.terminate();
      throw e;
    }
  }

  /** Runs frame `frame` on every worker (each takes its queued commands); returns their replies. */
  frame(frame: number): (FrameChanges | undefined)[] {
    const entries = this.members.map((m) => {
      const roots = new Float64Array(8 * m.chars.length);
      m.chars.forEach((i, j) => roots.set(this.states[i].root, 8 * j));
      const e: LogEntry = { frame, ops: m.ops.splice(0), roots };
      m.log.push(e);
      return e;
    });
    return this.runAll(OP_FRAME, (w) => ({ frame, ops: entries[w].ops })) as (FrameChanges | undefined)[];
  }

  /** Every worker's snapshot of its characters. */
  snapshot(): WorldSnapshot[] {
    return this.runAll(OP_SNAPSHOT, () => undefined) as WorldSnapshot[];
  }

  /** Restores every worker from its part; the parts become the checkpoint. */
  restore(parts: readonly WorldSnapshot[]): FrameChanges[] {
    const out = this.runAll(OP_RESTORE, (w) => parts[w]) as FrameChanges[];
    this.members.forEach((m, w) => { m.checkpoint = parts[w]; m.log = []; });
    return out;
  }

  /** Every worker back to its start (frame 0); checkpoints and logs are dropped. */
  restoreStart(): FrameChanges[] {
    const out = this.runAll(OP_RESET, () => undefined) as FrameChanges[];
    for (const m of this.members) { m.checkpoint = null; m.log = []; }
    return out;
  }

  /** Takes a checkpoint if `frame` (frames done) is due. */
  maybeCheckpoint(frame: number): void {
    const every = this.options.checkpointEvery;
    if (every > 0 && frame % every === 0) this.checkpoint();
  }

  /** Asks every worker for a checkpoint now (they post it; see keepCheckpoint). */
  checkpoint(): void {
    this.runAll(OP_CHECKPOINT, () => undefined);
  }

  /** Fault injection for tests: worker w leaves its loop without answering and closes, as a crash would. */
  crash(w: number): void {
    this.issue(w, OP_CRASH, undefined);
  }

  /** Tells every worker to stop, and terminates them (the spare too). */
  dispose(): void {
    this.members.forEach((m, w) => {
      if (m.exited === null) this.issue(w, OP_STOP, undefined);
      m.exited = 'disposed';
      m.handle.terminate();
    });
    if (this.spare !== null && this.spare.role < 0) this.spare.handle.terminate();
    this.spare = null;
  }

  /**
   * Issues `op` to every worker and waits for all; a lost worker is recovered and, unless the
   * recovery's replay already covered the op (a frame: the log ends with its entry, so the
   * replay also leaves the frame's roots in shared memory), the op is issued again.
   */
  private runAll(op: number, command: (w: number) => unknown): unknown[] {
    const k = this.members.length;
    const replies: unknown[] = new Array(k);
    const replayed = new Uint8Array(k);
    for (let w = 0; w < k; w++) {
      if (this.members[w].exited !== null) {
        const last = this.recover(w, this.members[w].exited as string);
        if (op === OP_FRAME) { replies[w] = last; replayed[w] = 1; continue; }
      }
      this.issue(w, op, command(w));
    }
    for (let w = 0; w < k; w++) {
      if (replayed[w] === 1) continue;
      if (this.await(w)) { replies[w] = this.read(w); continue; }
      const last = this.recover(w, `no answer within ${this.options.timeoutMs} ms`);
      if (op === OP_FRAME) { replies[w] = last; continue; }
      this.issue(w, op, command(w));
      if (!this.await(w)) throw new Error(`[workers] pose worker ${w} was restarted and still does not answer`);
      replies[w] = this.read(w);
    }
    return replies;
  }

  private issue(w: number, op: number, command: unknown): void {
    const b = w * CONTROL_WORDS, ctrl = this.ctrl;
    this.members[w].command.write(command);
    Atomics.store(ctrl, b + OP, op);
    Atomics.add(ctrl, b + GO, 1);
    Atomics.notify(ctrl, b + GO);
  }

  /** Blocks until worker w is done with its operation; false after the timeout. */
  private await(w: number): boolean {
    const b = w * CONTROL_WORDS, ctrl = this.ctrl, want = Atomics.load(ctrl, b + GO);
    const deadline = Date.now() + this.options.timeoutMs;
    for (let done = Atomics.load(ctrl, b + DONE); done !== want; done = Atomics.load(ctrl, b + DONE)) {
      const left = deadline - Date.now();
      if (left <= 0) return false;
      Atomics.wait(ctrl, b + DONE, done, left);
    }
    return true;
  }

  private read(w: number): unknown {
    const reply = this.members[w].reply.read();
    if (Atomics.load(this.ctrl, w * CONTROL_WORDS + FAILED) === 1) throw new Error(`[workers] pose worker ${w} failed: ${(reply as { error: string }).error}`);
    return reply;
  }

  private writeRoots(w: number, roots: Float64Array): void {
    this.members[w].chars.forEach((i, j) => this.states[i].root.set(roots.subarray(8 * j, 8 * j + 8)));
  }

  /**
   * Restarts worker w, restores its checkpoint and replays its log (during a frame the log
   * ends with that frame's entry); returns the last replayed frame's reply. Synchronous: the
   * new thread starts on its own, and this one waits for it.
   */
  private recover(w: number, why: string): unknown {
    const m = this.members[w], b = w * CONTROL_WORDS, ctrl = this.ctrl;
    // A new generation first: a worker given up on that is still running stops on seeing it.
    const generation = Atomics.add(ctrl, b + GENERATION, 1) + 1;
    Atomics.notify(ctrl, b + GO);
    m.handle.terminate();
    for (let q = 0; q < CONTROL_WORDS; q++) if (q !== GENERATION) Atomics.store(ctrl, b + q, 0);
    const spare = this.spare, sb = this.spareInit.spareBase;
    if (spare !== null && Atomics.load(ctrl, sb + SPARE_READY) === 1) {
      // the spare, loaded and waiting, becomes this member through shared memory alone
      const activation: SpareActivation = {
        member: w, generation, controlBase: b, scene: m.init.scene, offsets: m.init.offsets, shapes: m.init.shapes,
        ...(m.checkpoint !== null ? { restore: m.checkpoint } : {}),
      };
      new ByteChannel(this.spareInit.activation.buffer, this.spareInit.activation.offset, this.spareInit.activation.bytes).write(activation);
      spare.role = w;
      m.handle = spare.handle;
      m.exited = null;
      Atomics.store(ctrl, sb + SPARE_READY, 0);
      Atomics.add(ctrl, sb + SPARE_GO, 1);
      Atomics.notify(ctrl, sb + SPARE_GO);
      this.startSpare(); // the next spare loads while this thread goes on
    } else {
      const handle = this.options.spawn();
      m.handle = handle;
      m.exited = null;
      handle.onMessage((data) => {
        const msg = data as PoseWorkerHello;
        if (msg.kind === 'checkpoint' && m.handle === handle) keepCheckpoint(m, msg.frame, msg.snapshot);
      });
      handle.onExit((reason) => { if (m.handle === handle) m.exited = reason; });
      handle.post({ ...m.init, generation, ...(m.checkpoint === null ? {} : { restore: m.checkpoint }) });
    }
    const deadline = Date.now() + Math.max(this.options.timeoutMs, 30_000);
    while (Atomics.load(ctrl, b + READY) !== 1) {
      const left = deadline - Date.now();
      if (left <= 0) throw new Error(`[workers] pose worker ${w} was lost (${why}) and could not be restarted`);
      Atomics.wait(ctrl, b + READY, 0, left);
    }
    const step = (op: number, command: unknown): unknown => {
      this.issue(w, op, command);
      if (!this.await(w)) throw new Error(`[workers] pose worker ${w} was restarted and does not answer`);
      return this.read(w);
    };
    let last: unknown;
    for (const e of m.log) {
      this.writeRoots(w, e.roots);
      last = step(OP_FRAME, { frame: e.frame, ops: e.ops });
    }
    this.recoveries++;
    this.options.onRecover?.(w, why);
    return last;
  }
}
