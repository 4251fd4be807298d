/**
 * The pose worker's side (environment-neutral: the entry files give it its port): a core
 * world of this worker's characters, without navigation, stepped one frame per OP_FRAME.
 * Before the frame it applies the simulation's commands and takes each root from shared
 * memory; after it, it writes back the root (root motion applied), the claim, parameters,
 * the pose, its model-space transforms and morph weights, and replies with what changed.
 */
import type { ClipLibrary } from '../../core/clip/index.ts';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { createWorld, type World, type WorldSnapshot } from '../../core/world/index.ts';
import { ByteChannel } from './channel.ts';
import {
  DONE, FAILED, GENERATION, GO, OP, OP_CHECKPOINT, OP_CRASH, OP_FRAME, OP_RESET, OP_RESTORE, OP_SNAPSHOT, OP_STOP, READY,
  type FrameChanges, type FrameCommands, type PoseWorkerHello, type PoseWorkerInit,
} from './protocol.ts';
import { characterState, type CharacterState } from './shared-state.ts';

/** What the host needs besides its init message. */
export interface PoseHostEnv { readonly registry: PoseNodeRegistry; readonly clips: ClipLibrary }

/** A pose worker's world and its shared memory. */
export class PoseHost {
  readonly world: World;
  private readonly states: CharacterState[];
  private readonly command: ByteChannel;
  private readonly reply: ByteChannel;
  private readonly control: Int32Array;
  private readonly base: number;
  private readonly statuses: (string | undefined)[][];
  private readonly bypassed: Uint8Array[];
  private readonly chorIds: (readonly string[])[];
  private readonly paramNames: (readonly string[])[];
  private readonly heard: [number, { type: string; data?: unknown }][] = [];
  private readonly generation: number;

  /** `emit` posts to the pool (checkpoints). */
  constructor(init: PoseWorkerInit, env: PoseHostEnv, private readonly emit: (message: PoseWorkerHello) => void) {
    this.world = createWorld(init.scene, { registry: env.registry, clips: env.clips, ...(init.poseKernel !== undefined ? { poseKernel: init.poseKernel } : {}) });
    if (init.restore !== undefined) this.world.restore(init.restore);
    const ids = init.scene.characters.map((c) => c.id);
    this.states = this.world.characters.map((c) => {
      const k = ids.indexOf(c.id);
      return characterState(init.state, init.offsets[k], init.shapes[k]);
    });
    this.command = new ByteChannel(init.command.buffer, init.command.offset, init.command.bytes);
    this.reply = new ByteChannel(init.reply.buffer, init.reply.offset, init.reply.bytes);
    this.control = new Int32Array(init.control);
    this.base = init.controlBase;
    this.chorIds = this.world.characters.map((c) => c.coordinator.choreographerIds());
    this.paramNames = this.world.characters.map((c) => c.coordinator.paramNames());
    this.statuses = this.chorIds.map((ids) => ids.map(() => undefined));
    this.bypassed = this.chorIds.map((ids) => new Uint8Array(ids.length));
    this.world.characters.forEach((c, i) => c.coordinator.subscribe((m) => { this.heard.push([i, m]); }));
    for (let i = 0; i < this.states.length; i++) this.writeBack(i);
    this.generation = init.generation ?? 0;
    if (Atomics.load(this.control, this.base + GENERATION) !== this.generation) return; // already given up on
    Atomics.store(this.control, this.base + READY, 1);
    Atomics.notify(this.control, this.base + READY);
  }

  /** Every character's statuses and bypass flags as they stand (for the ready message). */
  initialChanges(): FrameChanges {
    const changes: FrameChanges = {};
    for (let i = 0; i < this.states.length; i++) { this.bypassed[i].fill(2); this.diff(i, changes, true); }
    return changes;
  }

  /** Blocks on the control words and runs operations until OP_STOP. */
  loop(): void {
    const ctrl = this.control, b = this.base;
    let seen = Atomics.load(ctrl, b + DONE);
    for (;;) {
      Atomics.wait(ctrl, b + GO, seen);
      if (Atomics.load(ctrl, b + GENERATION) !== this.generation) return; // replaced by a restart
      seen = Atomics.load(ctrl, b + GO);
      const op = Atomics.load(ctrl, b + OP);
      if (op === OP_CRASH) return; // fault injection: gone without a word
      let stop = false;
      try {
        Atomics.store(ctrl, b + FAILED, 0);
        if (op === OP_FRAME) this.frame();
        else if (op === OP_SNAPSHOT) this.reply.write(this.world.snapshot());
        else if (op === OP_RESTORE) this.restore();
        else if (op === OP_RESET) this.restoreStart();
        else if (op === OP_CHECKPOINT) this.emit({ kind: 'checkpoint', frame: this.world.frame, snapshot: this.world.snapshot() });
        else if (op === OP_STOP) stop = true;
      } catch (e) {
        this.reply.write({ error: e instanceof Error ? `${e.message}\n${e.stack ?? ''}` : String(e) });
        Atomics.store(ctrl, b + FAILED, 1);
      }
      if (Atomics.load(ctrl, b + GENERATION) !== this.generation) return; // replaced by a restart meanwhile
      Atomics.store(ctrl, b + DONE, seen);
      Atomics.notify(ctrl, b + DONE);
      if (stop) return;
    }
  }

  private frame(): void {
    const cmds = this.command.read() as FrameCommands;
    const chars = this.world.characters;
    if (cmds.frame !== this.world.frame) throw new Error(`[pose worker] asked for frame ${cmds.frame} at frame ${this.world.frame}`);
    for (const op of cmds.ops) {
      const co = chars[op.c].coordinator;
      if (op.k === 'param') {
        const name = this.paramNames[op.c][op.i];
        if (op.now) co.setParamNow(name, op.v); else co.setParam(name, op.v);
      } else if (op.k === 'send') co.send(op.to, op.m);
      else co.broadcast(op.m);
    }
    for (let i = 0; i < chars.length; i++) {
      const root = chars[i].root, s = this.states[i].root;
      for (let k = 0; k < 3; k++) { root.position[k] = s[k]; root.velocity[k] = s[3 + k]; }
      root.heading = s[6];
      root.angularVelocity = s[7];
    }
    this.heard.length = 0;
    this.world.step(1);
    const changes: FrameChanges = {};
    for (let i = 0; i < chars.length; i++) {
      this.writeBack(i);
      this.diff(i, changes);
    }
    if (this.heard.length > 0) (changes as { heard?: FrameChanges['heard'] }).heard = this.heard.slice();
    this.reply.write(Object.keys(changes).length > 0 ? changes : undefined);
  }

  private restore(): void {
    this.world.restore(this.command.read() as WorldSnapshot);
    this.restored();
  }

  private restoreStart(): void {
    this.world.restoreStart();
    this.restored();
  }

  /** After a restore: every character's results into shared memory, and all statuses as the reply. */
  private restored(): void {
    for (let i = 0; i < this.states.length; i++) this.writeBack(i);
    this.reply.write(this.initialChanges());
  }

  /** Writes character i's results into shared memory. */
  private writeBack(i: number): void {
    const c = this.world.characters[i], s = this.states[i], co = c.coordinator;
    for (let k = 0; k < 3; k++) { s.root[k] = c.root.position[k]; s.root[3 + k] = c.root.velocity[k]; }
    s.root[6] = c.root.heading;
    s.root[7] = c.root.angularVelocity;
    const claim = co.rootClaim;
    s.flags[0] = claim.active ? 1 : 0;
    for (let k = 0; k < 3; k++) s.claim[k] = claim.position[k];
    s.claim[3] = claim.heading;
    const names = this.paramNames[i], n = names.length;
    for (let p = 0; p < n; p++) { s.params[p] = co.getParam(names[p]); s.params[n + p] = co.getParamTarget(names[p]); }
    s.t.set(c.pose.t);
    s.r.set(c.pose.r);
    s.worldT.set(c.worldT);
    s.worldR.set(c.worldR);
    if (s.morphs.length > 0) s.morphs.set(co.morphWeights);
  }

  /** Adds character i's status, bypass and diagnostic changes (all of them when `all`). */
  private diff(i: number, changes: FrameChanges, all = false): void {
    const co = this.world.characters[i].coordinator, ids = this.chorIds[i], prev = this.statuses[i], byp = this.bypassed[i];
    const ch = changes as { status?: [number, number, string | null][]; bypass?: [number, number, 0 | 1][]; diagnostics?: [number, unknown][] };
    for (let j = 0; j < ids.length; j++) {
      const st = co.status(ids[j]);
      if (all || st !== prev[j]) { prev[j] = st; (ch.status ??= []).push([i, j, st ?? null]); }
      const bp = co.isBypassed(ids[j]) ? 1 : 0;
      if (bp !== byp[j]) { byp[j] = bp; (ch.bypass ??= []).push([i, j, bp]); }
    }
    const ds = co.diagnostics();
    if (ds.length > 0) {
      for (const d of ds) (ch.diagnostics ??= []).push([i, d]);
      co.clearDiagnostics();
    }
  }
}

