/**
 * The per-character coordinator (DESIGN.md sections 3-5, paper 4.2-4.3): owns the
 * choreographer instances and their shadows, runs the compiled pose graph each frame,
 * smooths parameters, relays messages and broadcasts, and reports effective shares.
 *
 * Timing: messages sent with `send` and broadcasts published during frame f are delivered at
 * the start of frame f + 1, in the order they were made, so results never depend on who ran
 * first.
 */
import {
  blendPoses, blendPosesWasm, createBlendScratch, createPose, smoothParams,
  WasmSampledClip, wasmRestBytes, type BlendScratch, type Pose, type WasmBlendLayout, type WasmPoseArena,
} from '../pose/index.ts';
import { JsSampledClip, type ClipLibrary, type SampledClip } from '../clip/index.ts';

import type { SkeletonDef } from '../skeleton/index.ts';
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import { flatGround, type GroundQuery } from '../ground/index.ts';
import { computeShares, createShareState, type CompiledGraph, type ShareState } from '../posegraph/index.ts';
import type { AnyChoreographerType, Choreographer, FrameContext, Message, RandomSource, RootClaim, RootState, StepClock } from './choreographer.ts';
import type { PoseFilter, PoseNodeRegistry, PoseProbe } from './pose-node-types.ts';
import { createMessageBus, type MessageBus } from './message-bus.ts';
import { copyPlainState } from './plain-state.ts';
import { BlendDrop } from './blend-drop.ts';
import type { Coordinator, CoordinatorSnapshot } from './coordinator-api.ts';
import { CoordinatorShared, sharedBindServices } from './bind-shared.ts';

/** Options for {@link createCoordinator}. */
export interface CoordinatorOptions {
  readonly registry: PoseNodeRegistry;
  readonly skeleton: SkeletonDef;
  readonly clips: ClipLibrary;
  /**
   * A WebAssembly pose arena: when given, every pose slot lives in it and blends run the SIMD
   * kernel (same results as the JS kernel, bit for bit). Plain typed arrays and the JS
   * kernel when omitted.
   */
  readonly arena?: WasmPoseArena;
  /**
   * What the world's coordinators share (bind-time data, scratch poses; see bind-shared.ts);
   * its arena must be `arena`. Default: a set of its own.
   */
  readonly shared?: CoordinatorShared;
  /** The ground under the character (default: the plane y = 0). */
  readonly ground?: GroundQuery;
  /** Morph target names of the character's model (default none). */
  readonly morphTargets?: readonly string[];
}

const planIds = new WeakMap<CompiledGraph, number>();
/** A number per compiled plan, for keys of data shared per plan. */
function planId(plan: CompiledGraph): number {
  if (!planIds.has(plan)) planIds.set(plan, nextPlanId++);
  return planIds.get(plan)!;
}
let nextPlanId = 0;

/** How many diagnostics a coordinator keeps (the latest ones). */
export const MAX_COORDINATOR_DIAGNOSTICS = 64;

/** Bytes of arena a coordinator over `plan` needs (poses and bound blend layouts), rounded up. */
export function coordinatorArenaBytes(plan: CompiledGraph): number {
  const n = plan.nJoints;
  const pose = 32 * n + 64;
  let layouts = 0;
  for (const b of plan.blends) layouts += 64 + n * (16 + 4 * (b.inputSlots.length + 3));
  return (plan.nSlots + 1) * pose + layouts + wasmRestBytes(n);
}


/**
 * Checks a message against the schemas its choreographer's type declares: the message with
 * its data parsed (defaults filled), or why it is refused (`choreographer/unknown-message`,
 * `choreographer/bad-message`). A type without schemas takes every message as it is. Shared
 * by the coordinator and its mirror in another thread, so both refuse the same messages.
 */
export function checkMessage(type: AnyChoreographerType, id: string, message: Message): { readonly message: Message } | { readonly diagnostic: Diagnostic } {
  const schemas = type.messages;
  if (schemas === undefined) return { message };
  const path = ['nodes', id, 'messages', String(message.type)];
  const schema = Object.hasOwn(schemas, message.type) ? schemas[message.type] : undefined;
  if (schema === undefined) {
    return { diagnostic: diagnostic('choreographer/unknown-message', path, `"${id}" (${type.type}) does not accept "${message.type}"; it accepts ${Object.keys(schemas).join(', ')}.`) };
  }
  const parsed = schema.safeParse(message.data ?? {});
  if (!parsed.success) {
    const issue = parsed.error.issues[0];
    return { diagnostic: diagnostic('choreographer/bad-message', [...path, ...(issue?.path ?? []).map(String)], `"${message.type}" to "${id}" was refused: ${issue?.message ?? 'invalid data'}.`) };
  }
  return { message: { type: message.type, data: parsed.data } };
}

/** True when every translation and rotation of the pose is finite. Allocates: no. */
function isFinitePose(p: Pose): boolean {
  const t = p.t, r = p.r;
  for (let i = 0; i < t.length; i++) if (t[i] - t[i] !== 0) return false;
  for (let i = 0; i < r.length; i++) if (r[i] - r[i] !== 0) return false;
  return true;
}

/** Instantiates a coordinator over a compiled graph. Bind-time: allocates. */
export function createCoordinator(plan: CompiledGraph, options: CoordinatorOptions): Coordinator {
  return new PoseCoordinator(plan, options);
}

/**
 * The coordinator as a class, so that every character's instance shares one set of methods:
 * call sites stay monomorphic and the JIT optimizes them once for all characters.
 */
class PoseCoordinator implements Coordinator {
  readonly plan: CompiledGraph;
  readonly skeleton: SkeletonDef;
  readonly finalPose: Pose;
  private readonly arena: WasmPoseArena | undefined;
  private readonly slots: Pose[] = [];
  private readonly refValid: Uint8Array;
  private readonly bus: MessageBus = createMessageBus();
  private readonly chors: Choreographer[];
  private readonly filters: PoseFilter[];
  private readonly probes: PoseProbe[];
  private readonly chorIndex: Map<string, number>;
  private readonly paramIndex: Map<string, number>;
  private readonly nParams: number;
  private readonly current: Float64Array;
  private readonly target: Float64Array;
  private readonly previous: Float64Array;
  private readonly weights: Float64Array;
  private readonly shares: ShareState;
  private readonly scratch: BlendScratch;
  private readonly blendInputs: Pose[][];
  private readonly wasmLayouts: (WasmBlendLayout | null)[];
  private readonly blendWeights: Float64Array[];
  /** Level of detail in blends (blend-drop.ts). */
  private readonly blendDrop: BlendDrop;
  private readonly ctx: FrameContext;
  private readonly clips: ClipLibrary;
  private readonly shared: CoordinatorShared;
  private readonly chorTypes: AnyChoreographerType[];
  private readonly reported: Diagnostic[] = [];
  /** The last final pose that was finite and made without a throw. */
  private readonly lastGoodT: Float32Array;
  private readonly lastGoodR: Float32Array;
  /** True from a faulty frame until the next good one. */
  private faulted = false;
  /** The operation running now (for fault reports). */
  private opIndex = -1;
  readonly rootClaim: RootClaim;
  readonly morphTargets: readonly string[];
  readonly morphWeights: Float32Array;

  constructor(plan: CompiledGraph, options: CoordinatorOptions) {
    const { registry, skeleton, clips, arena } = options;
    this.plan = plan;
    this.skeleton = skeleton;
    this.arena = arena;
    this.clips = clips;
    for (let s = 0; s < plan.nSlots; s++) {
      const pose = arena ? arena.allocPose(skeleton) : createPose(skeleton);
      pose.has.set(plan.contributions[s]);
      this.slots.push(pose);
    }
    // The output reads its input's slot: the final pose is that slot, with no copy.
    this.finalPose = this.slots[plan.outputSlot];
    this.lastGoodT = this.finalPose.t.slice();
    this.lastGoodR = this.finalPose.r.slice();
    this.refValid = new Uint8Array(plan.blends.length);
    this.morphTargets = [...(options.morphTargets ?? [])];
    this.morphWeights = new Float32Array(this.morphTargets.length);
    this.rootClaim = { active: false, owner: '', position: new Float64Array(3), heading: 0 };
    this.chorTypes = plan.choreographers.map((c) => {
      const type = registry.choreographers.get(c.type);
      if (!type) throw new Error(`[coordinator] unknown choreographer type "${c.type}"`);
      return type;
    });
    const shared = options.shared ?? new CoordinatorShared(arena);
    if (shared.arena !== arena) throw new Error('[coordinator] the shared data belongs to another arena');
    this.shared = shared;
    this.chors = plan.choreographers.map((c, i) => this.chorTypes[i].create(c.params, {
      skeleton, clips, mask: c.mask, id: c.nodeId,
      paramIndex: (name) => plan.params.names.indexOf(name),
      clip: (name) => this.sampledClip(name),
      ...sharedBindServices(shared, skeleton, c.type),
      report: (d) => this.report(d),
      morphTargets: this.morphTargets,
      morphWeights: this.morphWeights,
    }));
    this.filters = plan.filters.map((f) => {
      const type = registry.filters.get(f.type);
      if (!type) throw new Error(`[coordinator] unknown filter type "${f.type}"`);
      return type.create(f.params, { skeleton, id: f.nodeId });
    });
    this.probes = plan.probes.map((p) => {
      const type = registry.probes.get(p.type);
      if (!type) throw new Error(`[coordinator] unknown probe type "${p.type}"`);
      return type.create(p.params, { skeleton, id: p.nodeId });
    });
    this.chorIndex = new Map(plan.choreographers.map((c, i) => [c.nodeId, i]));
    this.paramIndex = new Map(plan.params.names.map((n, i) => [n, i]));
    this.nParams = plan.params.names.length;
    this.current = Float64Array.from(plan.params.defaults);
    this.target = Float64Array.from(plan.params.defaults);
    this.previous = Float64Array.from(plan.params.defaults);
    this.weights = new Float64Array(plan.weights.constant.length);
    this.shares = createShareState(plan);
    this.scratch = shared.get(skeleton, 'coordinator:blendScratch', () => createBlendScratch(plan.nJoints));
    this.blendInputs = plan.blends.map((b) => Array.from(b.inputSlots, (s) => this.slots[s]));
    // One bound copy of each layout per world: the plan (and so its layouts) is the type's.
    this.wasmLayouts = plan.blends.map((b) => (arena ? shared.get(skeleton, `layout:${planId(plan)}:${b.nodeId}`, () => arena.bindLayout(b.layout, skeleton)) : null));
    const weights = this.weights;
    this.blendWeights = plan.blends.map((b) => weights.subarray(b.weightBase, b.weightBase + b.inputSlots.length));
    this.blendDrop = new BlendDrop(plan, this.chors);
    this.ctx = {
      dt: 0, time: 0, frame: 0, params: this.current,
      root: { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 },
      rng: { next: () => 0 },
      bus: this.bus,
      ground: options.ground ?? flatGround,
      rootClaim: this.rootClaim,
    };
    // Weights and shares follow the parameters; compute them once now, since a graph with
    // constant weights (or no parameters at all) never sees a parameter change.
    this.evaluateWeights();
    computeShares(plan, this.weights, this.shares);
  }

  /** Keeps a diagnostic, dropping the oldest beyond the cap. */
  private report(d: Diagnostic): void {
    if (this.reported.length >= MAX_COORDINATOR_DIAGNOSTICS) this.reported.shift();
    this.reported.push(d);
  }

  diagnostics(): readonly Diagnostic[] {
    return this.reported;
  }

  clearDiagnostics(): void {
    this.reported.length = 0;
  }

  /** The sampled clip `name` for this coordinator's kernel, made once per name. */
  private sampledClip(name: string): SampledClip | undefined {
    return this.shared.get(this.skeleton, `clip:${name}`, () => {
      const bound = this.clips.bound(name, this.skeleton);
      if (!bound) return undefined;
      return this.arena ? new WasmSampledClip(bound, this.arena) : new JsSampledClip(bound);
    });
  }

  private evaluateWeights(): void {
    const w = this.plan.weights, weights = this.weights, current = this.current;
    for (let k = 0; k < weights.length; k++) {
      let v = w.constant[k];
      const end = w.start[k] + w.count[k];
      for (let f = w.start[k]; f < end; f++) {
        const p = current[w.param[f]];
        v *= w.complement[f] === 1 ? 1 - p : p;
      }
      weights[k] = v;
    }
  }

  /** Delivers last frame's direct messages and broadcasts. */
  private deliver(): void {
    const bus = this.bus, chors = this.chors;
    // Most frames carry no messages: skip the swap and the memory traffic of touching every
    // character's queues for nothing.
    if (bus.isIdle()) return;
    bus.beginFrame();
    const nPending = bus.nPending();
    for (let i = 0; i < nPending; i++) chors[bus.pendingTarget(i)].receive(bus.pendingMessage(i));
    const nDelivering = bus.nDelivering();
    for (let i = 0; i < nDelivering; i++) {
      const m = bus.delivering(i);
      for (let c = 0; c < chors.length; c++) chors[c].onBroadcast?.(m);
    }
  }

  /** Hands this frame's delivered broadcasts to the outside listeners (after the frame). */
  private notifyListeners(): void {
    const bus = this.bus;
    const n = bus.nDelivering();
    for (let i = 0; i < n; i++) bus.notify(bus.delivering(i));
  }

  update(step: StepClock, root: RootState, rng: RandomSource): Pose {
    const ctx = this.ctx;
    ctx.dt = step.dt; ctx.time = step.time; ctx.frame = step.frame; ctx.root = root; ctx.rng = rng;
    this.rootClaim.active = false;
    this.opIndex = -1;
    try {
      this.deliver();
      this.advanceParams(step);
      this.runOps(ctx);
    } catch (e) {
      this.fault('coordinator/choreographer-threw', e);
      this.notifyListeners();
      return this.finalPose;
    }
    if (!isFinitePose(this.finalPose)) {
      this.fault('coordinator/non-finite-pose', undefined);
    } else {
      this.faulted = false;
      this.lastGoodT.set(this.finalPose.t);
      this.lastGoodR.set(this.finalPose.r);
    }
    this.notifyListeners();
    return this.finalPose;
  }

  /** Moves parameters toward their targets; recomputes weights and shares when any moved. */
  private advanceParams(step: StepClock): void {
    const plan = this.plan, shares = this.shares;
    const nParams = this.nParams;
    if (nParams > 0) {
      const current = this.current, previous = this.previous;
      smoothParams(current, this.target, plan.params.rates, plan.params.lo, plan.params.hi, nParams, step);
      let changed = false;
      for (let i = 0; i < nParams; i++) {
        if (current[i] !== previous[i]) {
          changed = true;
          previous[i] = current[i];
        }
      }
      if (changed) {
        this.evaluateWeights();
        computeShares(plan, this.weights, shares);
      }
    }
  }

  /** Runs the plan's operations in order (opIndex tells which one runs, for fault reports). */
  private runOps(ctx: FrameContext): void {
    const plan = this.plan, slots = this.slots, shares = this.shares;
    const ops = plan.ops;
    for (let k = 0; k < ops.length; k++) {
      const op = ops[k];
      this.opIndex = k;
      switch (op.op) {
        case 'choreographer': {
          const c = plan.choreographers[op.index];
          const shadow = slots[c.slot];
          if (c.inputSlot >= 0) {
            const input = slots[c.inputSlot];
            shadow.t.set(input.t);
            shadow.r.set(input.r);
          }
          // A bypassed generator keeps its last shadow; a bypassed transformer passes its input through.
          if (shares.bypassed[op.index] === 0) this.chors[op.index].update(ctx, shadow);
          break;
        }
        case 'blend':
          this.runBlend(op.index);
          break;
        case 'filter': {
          const f = plan.filters[op.index];
          const out = slots[f.slot], input = slots[f.inputSlot];
          out.t.set(input.t);
          out.r.set(input.r);
          this.filters[op.index].apply(ctx, out);
          break;
        }
        case 'probe':
          this.probes[op.index].check(ctx, slots[plan.probes[op.index].inputSlot]);
          break;
      }
    }
  }

  /**
   * Blend i, less the inputs level of detail drops this frame (see blend-drop.ts): a copy
   * when one input is left, the blend with their weights at zero, or the whole blend.
   */
  private runBlend(i: number): void {
    const b = this.plan.blends[i];
    const out = this.slots[b.slot], inputs = this.blendInputs[i];
    const choice = this.blendDrop.choose(i, this.blendWeights[i], this.shares.bypassed);
    if (choice.copy >= 0) {
      const src = inputs[choice.copy];
      out.t.set(src.t);
      out.r.set(src.r);
      if (out.channels.length === src.channels.length) out.channels.set(src.channels);
    } else {
      const refValid = this.refValid[i] === 1;
      const wl = this.wasmLayouts[i];
      if (this.arena !== undefined && wl !== null) {
        blendPosesWasm(this.arena, wl, out, inputs, choice.weights, b.layout, this.scratch, this.skeleton, refValid);
      } else {
        blendPoses(out, inputs, choice.weights, b.layout, this.scratch, this.skeleton, refValid);
      }
    }
    this.refValid[i] = 1;
  }

  /**
   * A choreographer (or filter) threw, or the final pose is not finite: the character keeps
   * its last good pose and root, and one diagnostic says who did it (until a good frame).
   * Cold path.
   */
  private fault(code: 'coordinator/choreographer-threw' | 'coordinator/non-finite-pose', error: unknown): void {
    const report = !this.faulted;
    this.faulted = true;
    if (report) this.report(this.faultDiagnostic(code, error));
    this.finalPose.t.set(this.lastGoodT);
    this.finalPose.r.set(this.lastGoodR);
    this.rootClaim.active = false;
  }

  /** Who faulted: the node that threw, or the first choreographer whose shadow is not finite. */
  private faultDiagnostic(code: 'coordinator/choreographer-threw' | 'coordinator/non-finite-pose', error: unknown): Diagnostic {
    const ops = this.plan.ops;
    const name = (k: number): string => {
      const op = ops[k];
      if (op === undefined) return 'the pose graph';
      if (op.op === 'choreographer') return `"${this.plan.choreographers[op.index].nodeId}"`;
      if (op.op === 'filter') return `filter "${this.plan.filters[op.index].nodeId}"`;
      return `node ${k}`;
    };
    if (code === 'coordinator/choreographer-threw') {
      const who = name(this.opIndex);
      const why = error instanceof Error ? error.message : String(error);
      return diagnostic(code, ['nodes', who.replace(/"/g, '')], `${who} threw (${why}); the character keeps its last good pose`);
    }
    let who = 'the pose graph';
    for (let k = 0; k < ops.length; k++) {
      const op = ops[k];
      if (op.op === 'choreographer' && !isFinitePose(this.slots[this.plan.choreographers[op.index].slot])) { who = name(k); break; }
    }
    return diagnostic(code, ['nodes', who.replace(/"/g, '')], `${who} produced a pose that is not finite (NaN or infinite); the character keeps its last good pose`);
  }

  private index(name: string): number {
    const i = this.paramIndex.get(name);
    return i === undefined ? -1 : i;
  }

  paramNames(): readonly string[] {
    return this.plan.params.names;
  }

  setParam(name: string, value: number): boolean {
    const i = this.index(name);
    if (i < 0 || !Number.isFinite(value)) return false;
    this.target[i] = Math.min(this.plan.params.hi[i], Math.max(this.plan.params.lo[i], value));
    return true;
  }

  setParamNow(name: string, value: number): boolean {
    const i = this.index(name);
    if (i < 0 || !Number.isFinite(value)) return false;
    this.target[i] = this.current[i] = Math.min(this.plan.params.hi[i], Math.max(this.plan.params.lo[i], value));
    return true;
  }

  getParam(name: string): number {
    const i = this.index(name);
    return i < 0 ? NaN : this.current[i];
  }

  getParamTarget(name: string): number {
    const i = this.index(name);
    return i < 0 ? NaN : this.target[i];
  }

  choreographerIds(): readonly string[] {
    return this.plan.choreographers.map((c) => c.nodeId);
  }

  send(id: string, message: Message): boolean {
    const c = this.chorIndex.get(id);
    if (c === undefined) return false;
    const checked = checkMessage(this.chorTypes[c], id, message);
    if ('diagnostic' in checked) {
      this.report(checked.diagnostic);
      return false;
    }
    this.bus.queue(c, checked.message);
    return true;
  }

  broadcast(message: Message): void {
    this.bus.broadcast(message);
  }

  subscribe(listener: (message: Message) => void): () => void {
    return this.bus.subscribe(listener);
  }

  shareOf(id: string): Float32Array | undefined {
    const c = this.chorIndex.get(id);
    if (c === undefined) return undefined;
    const n = this.plan.nJoints;
    return this.shares.choreographer.subarray(c * n, (c + 1) * n);
  }

  shadowOf(id: string): { readonly pose: Pose; readonly mask: Uint8Array } | undefined {
    const c = this.chorIndex.get(id);
    if (c === undefined) return undefined;
    const pc = this.plan.choreographers[c];
    return { pose: this.slots[pc.slot], mask: pc.mask };
  }

  isPassive(id: string): boolean {
    const c = this.chorIndex.get(id);
    return c !== undefined && this.plan.choreographers[c].inputSlot >= 0 && this.chors[c].passive?.() === true;
  }

  isBypassed(id: string): boolean {
    const c = this.chorIndex.get(id);
    return c !== undefined && this.shares.bypassed[c] === 1;
  }

  status(id: string): string | undefined {
    const c = this.chorIndex.get(id);
    return c === undefined ? undefined : this.chors[c].status?.();
  }

  private nodeStates(): object[] {
    return [...this.chors.map((c) => c.state), ...this.filters.map((f) => f.state), ...this.probes.map((p) => p.state)];
  }

  dispose(): void {
    for (const c of this.chors) c.dispose?.();
  }

  snapshot(): CoordinatorSnapshot {
    return {
      current: this.current.slice(), target: this.target.slice(),
      nodeStates: this.nodeStates().map((s) => structuredClone(s)),
      slotT: this.slots.map((p) => p.t.slice()), slotR: this.slots.map((p) => p.r.slice()),
      refValid: this.refValid.slice(),
      ...this.bus.snapshot(),
    };
  }

  restore(snap: CoordinatorSnapshot): void {
    this.current.set(snap.current);
    this.target.set(snap.target);
    this.previous.fill(NaN); // recompute weights and shares on the next update
    const states = this.nodeStates();
    for (let i = 0; i < states.length; i++) copyPlainState(states[i], snap.nodeStates[i]);
    for (let s = 0; s < this.slots.length; s++) {
      this.slots[s].t.set(snap.slotT[s]);
      this.slots[s].r.set(snap.slotR[s]);
    }
    this.refValid.set(snap.refValid);
    this.bus.restore(snap);
  }
}
