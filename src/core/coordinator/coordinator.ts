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
  blendPoses, blendPosesWasm, copyPose, createBlendScratch, createPose, smoothParams,
  type BlendScratch, type Pose, type WasmBlendLayout, type WasmPoseArena,
} from '../pose/index.ts';
import type { ClipLibrary } from '../clip/index.ts';

import type { SkeletonDef } from '../skeleton/index.ts';
import { computeShares, createShareState, type CompiledGraph, type ShareState } from '../posegraph/index.ts';
import type { Choreographer, FrameContext, Message, RandomSource, RootState, StepClock } from './choreographer.ts';
import type { PoseFilter, PoseNodeRegistry, PoseProbe } from './pose-node-types.ts';
import { createMessageBus, type MessageBus } from './message-bus.ts';
import { copyPlainState } from './plain-state.ts';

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
}

/** Bytes of arena a coordinator over `plan` needs (poses and bound blend layouts), rounded up. */
export function coordinatorArenaBytes(plan: CompiledGraph): number {
  const n = plan.nJoints;
  const pose = 32 * n + 64;
  let layouts = 0;
  for (const b of plan.blends) layouts += 64 + n * (16 + 4 * (b.inputSlots.length + 3));
  return (plan.nSlots + 1) * pose + layouts;
}

/** Plain-data snapshot of a coordinator: parameters, choreographer/filter/probe state, shadows. */
export interface CoordinatorSnapshot {
  readonly current: Float64Array;
  readonly target: Float64Array;
  readonly nodeStates: readonly unknown[];
  readonly slotT: readonly Float32Array[];
  readonly slotR: readonly Float32Array[];
  readonly refValid: Uint8Array;
  readonly pending: readonly { readonly to: number; readonly message: Message }[];
  readonly broadcasts: readonly Message[];
}

/** A running coordinator for one character. */
export interface Coordinator {
  readonly plan: CompiledGraph;
  readonly skeleton: SkeletonDef;
  /** The final pose, rewritten by every {@link Coordinator.update}. */
  readonly finalPose: Pose;
  /** Runs one frame and returns {@link Coordinator.finalPose}. Allocates: no. */
  update(step: StepClock, root: RootState, rng: RandomSource): Pose;
  paramNames(): readonly string[];
  /** Sets a parameter's target; false for an unknown name. The value follows at its rate. */
  setParam(name: string, target: number): boolean;
  /** Sets a parameter's value and target at once (no smoothing); false for an unknown name. */
  setParamNow(name: string, value: number): boolean;
  /** The parameter's current (smoothed) value, or NaN for an unknown name. */
  getParam(name: string): number;
  getParamTarget(name: string): number;
  choreographerIds(): readonly string[];
  /** Queues a message for one choreographer (delivered next frame); false for an unknown id. */
  send(choreographerId: string, message: Message): boolean;
  /** Publishes a broadcast from outside (delivered next frame to every choreographer). */
  broadcast(message: Message): void;
  /** Listens to every broadcast as it is delivered; returns the unsubscribe function. */
  subscribe(listener: (message: Message) => void): () => void;
  /** A choreographer's provenance share of every joint at the output (a live view). */
  shareOf(choreographerId: string): Float32Array | undefined;
  /** True when level of detail bypasses the choreographer this frame. */
  isBypassed(choreographerId: string): boolean;
  status(choreographerId: string): string | undefined;
  snapshot(): CoordinatorSnapshot;
  restore(snapshot: CoordinatorSnapshot): void;
}

/** Instantiates a coordinator over a compiled graph. Bind-time: allocates. */
export function createCoordinator(plan: CompiledGraph, options: CoordinatorOptions): Coordinator {
  const { registry, skeleton, clips } = options;
  const arena = options.arena;
  const alloc = arena ? (s: SkeletonDef) => arena.allocPose(s) : (s: SkeletonDef) => createPose(s);
  const slots: Pose[] = [];
  for (let s = 0; s < plan.nSlots; s++) {
    const pose = alloc(skeleton);
    pose.has.set(plan.contributions[s]);
    slots.push(pose);
  }
  const finalPose = alloc(skeleton);
  const refValid = new Uint8Array(plan.blends.length);
  const bus: MessageBus = createMessageBus();
  const chors: Choreographer[] = plan.choreographers.map((c) => {
    const type = registry.choreographers.get(c.type);
    if (!type) throw new Error(`[coordinator] unknown choreographer type "${c.type}"`);
    return type.create(c.params, { skeleton, clips, mask: c.mask, id: c.nodeId, paramIndex: (name) => plan.params.names.indexOf(name) });
  });
  const filters: PoseFilter[] = plan.filters.map((f) => {
    const type = registry.filters.get(f.type);
    if (!type) throw new Error(`[coordinator] unknown filter type "${f.type}"`);
    return type.create(f.params, { skeleton, id: f.nodeId });
  });
  const probes: PoseProbe[] = plan.probes.map((p) => {
    const type = registry.probes.get(p.type);
    if (!type) throw new Error(`[coordinator] unknown probe type "${p.type}"`);
    return type.create(p.params, { skeleton, id: p.nodeId });
  });
  const chorIndex = new Map(plan.choreographers.map((c, i) => [c.nodeId, i]));
  const paramIndex = new Map(plan.params.names.map((n, i) => [n, i]));
  const nParams = plan.params.names.length;
  const current = Float64Array.from(plan.params.defaults);
  const target = Float64Array.from(plan.params.defaults);
  const previous = new Float64Array(nParams).fill(NaN);
  const weights = new Float64Array(plan.weights.constant.length);
  const shares: ShareState = createShareState(plan);
  const scratch: BlendScratch = createBlendScratch(plan.nJoints);
  const blendInputs: Pose[][] = plan.blends.map((b) => Array.from(b.inputSlots, (s) => slots[s]));
  const wasmLayouts: (WasmBlendLayout | null)[] = plan.blends.map((b) => (arena ? arena.bindLayout(b.layout) : null));
  const blendWeights: Float64Array[] = plan.blends.map((b) => weights.subarray(b.weightBase, b.weightBase + b.inputSlots.length));
  const ctx: FrameContext = {
    dt: 0, time: 0, frame: 0, params: current,
    root: { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 },
    rng: { next: () => 0 },
    bus,
  };

  function evaluateWeights(): void {
    const w = plan.weights;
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

  function deliver(): void {
    bus.beginFrame();
    for (let i = 0; i < bus.nPending(); i++) chors[bus.pendingTarget(i)].receive(bus.pendingMessage(i));
    for (let i = 0; i < bus.nDelivering(); i++) {
      const m = bus.delivering(i);
      for (let c = 0; c < chors.length; c++) chors[c].onBroadcast?.(m);
      bus.notify(m);
    }
  }

  // Weights and shares follow the parameters; compute them once now, since a graph with
  // constant weights (or no parameters at all) never sees a parameter change.
  evaluateWeights();
  computeShares(plan, weights, shares);

  function update(step: StepClock, root: RootState, rng: RandomSource): Pose {
    ctx.dt = step.dt; ctx.time = step.time; ctx.frame = step.frame; ctx.root = root; ctx.rng = rng;
    deliver();
    smoothParams(current, target, plan.params.rates, plan.params.lo, plan.params.hi, nParams, step);
    let changed = false;
    for (let i = 0; i < nParams; i++) if (current[i] !== previous[i]) { changed = true; previous[i] = current[i]; }
    if (changed) {
      evaluateWeights();
      computeShares(plan, weights, shares);
    }
    const ops = plan.ops;
    for (let k = 0; k < ops.length; k++) {
      const op = ops[k];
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
          if (shares.bypassed[op.index] === 0) chors[op.index].update(ctx, shadow);
          break;
        }
        case 'blend': {
          const b = plan.blends[op.index];
          const wl = wasmLayouts[op.index];
          if (arena && wl) blendPosesWasm(arena, wl, slots[b.slot], blendInputs[op.index], blendWeights[op.index], b.layout, scratch, skeleton, refValid[op.index] === 1);
          else blendPoses(slots[b.slot], blendInputs[op.index], blendWeights[op.index], b.layout, scratch, skeleton, refValid[op.index] === 1);
          refValid[op.index] = 1;
          break;
        }
        case 'filter': {
          const f = plan.filters[op.index];
          const out = slots[f.slot], input = slots[f.inputSlot];
          out.t.set(input.t);
          out.r.set(input.r);
          filters[op.index].apply(ctx, out);
          break;
        }
        case 'probe':
          probes[op.index].check(ctx, slots[plan.probes[op.index].inputSlot]);
          break;
      }
    }
    const out = slots[plan.outputSlot];
    finalPose.t.set(out.t);
    finalPose.r.set(out.r);
    finalPose.has.set(out.has);
    return finalPose;
  }

  function index(name: string): number {
    const i = paramIndex.get(name);
    return i === undefined ? -1 : i;
  }

  const nodeStates = (): object[] => [...chors.map((c) => c.state), ...filters.map((f) => f.state), ...probes.map((p) => p.state)];

  return {
    plan, skeleton, finalPose, update,
    paramNames: () => plan.params.names,
    setParam(name, value) {
      const i = index(name);
      if (i < 0 || !Number.isFinite(value)) return false;
      target[i] = Math.min(plan.params.hi[i], Math.max(plan.params.lo[i], value));
      return true;
    },
    setParamNow(name, value) {
      const i = index(name);
      if (i < 0 || !Number.isFinite(value)) return false;
      target[i] = current[i] = Math.min(plan.params.hi[i], Math.max(plan.params.lo[i], value));
      return true;
    },
    getParam: (name) => (index(name) < 0 ? NaN : current[index(name)]),
    getParamTarget: (name) => (index(name) < 0 ? NaN : target[index(name)]),
    choreographerIds: () => plan.choreographers.map((c) => c.nodeId),
    send(id, message) {
      const c = chorIndex.get(id);
      if (c === undefined) return false;
      bus.queue(c, message);
      return true;
    },
    broadcast: (message) => bus.broadcast(message),
    subscribe: (listener) => bus.subscribe(listener),
    shareOf(id) {
      const c = chorIndex.get(id);
      if (c === undefined) return undefined;
      return shares.choreographer.subarray(c * plan.nJoints, (c + 1) * plan.nJoints);
    },
    isBypassed: (id) => {
      const c = chorIndex.get(id);
      return c !== undefined && shares.bypassed[c] === 1;
    },
    status: (id) => {
      const c = chorIndex.get(id);
      return c === undefined ? undefined : chors[c].status?.();
    },
    snapshot() {
      return {
        current: current.slice(), target: target.slice(),
        nodeStates: nodeStates().map((s) => structuredClone(s)),
        slotT: slots.map((p) => p.t.slice()), slotR: slots.map((p) => p.r.slice()),
        refValid: refValid.slice(),
        ...bus.snapshot(),
      };
    },
    restore(snap) {
      current.set(snap.current);
      target.set(snap.target);
      previous.fill(NaN);
      const states = nodeStates();
      for (let i = 0; i < states.length; i++) copyPlainState(states[i], snap.nodeStates[i]);
      for (let s = 0; s < slots.length; s++) {
        slots[s].t.set(snap.slotT[s]);
        slots[s].r.set(snap.slotR[s]);
      }
      refValid.set(snap.refValid);
      bus.restore(snap);
      copyPose(finalPose, slots[plan.outputSlot]);
    },
  };
}
