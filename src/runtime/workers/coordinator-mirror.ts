/**
 * The simulation's stand-in for a coordinator that runs in a pose worker. It answers what
 * bodies and capability runners ask between frames (parameter values and targets, each
 * choreographer's status and bypass flag, the root claim, diagnostics, the final pose) from
 * what the worker wrote after the last frame, and queues what they do (parameters, messages,
 * broadcasts) for the worker to apply before the next one: the same next-frame rule the
 * coordinator keeps in one thread, so both give the same poses. Messages are checked here
 * with the same schemas (checkMessage), so a refusal is reported at once, as in one thread.
 * Broadcast listeners hear a frame's broadcasts after it, as the coordinator's do.
 */
import {
  checkMessage, MAX_COORDINATOR_DIAGNOSTICS, type AnyChoreographerType, type Coordinator, type CoordinatorSnapshot, type Message,
  type PoseNodeRegistry, type RootClaim,
} from '../../core/coordinator/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import type { CompiledGraph } from '../../core/posegraph/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import type { PoseCommand } from './protocol.ts';
import type { CharacterState } from './shared-state.ts';

/** A coordinator in another thread, seen from the simulation. */
export class CoordinatorMirror implements Coordinator {
  readonly finalPose: Pose;
  readonly rootClaim: RootClaim;
  readonly morphTargets: readonly string[];
  readonly morphWeights: Float32Array;
  private readonly current: Float64Array;
  private readonly target: Float64Array;
  private readonly statuses: (string | undefined)[];
  private readonly bypassed: Uint8Array;
  private readonly reported: Diagnostic[] = [];
  private listeners: readonly ((m: Message) => void)[] = [];
  private readonly chorIndex: Map<string, number>;
  private readonly paramIndex: Map<string, number>;
  private readonly types: AnyChoreographerType[];

  /**
   * `ops` is the worker's command queue, `c` this character's index in the worker, `state`
   * its shared state (read in `absorb`).
   */
  constructor(
    readonly plan: CompiledGraph, readonly skeleton: SkeletonDef, registry: PoseNodeRegistry, morphTargets: readonly string[],
    private readonly state: CharacterState, private readonly ops: PoseCommand[], private readonly c: number,
  ) {
    const n = skeleton.parents.length;
    this.finalPose = { nJoints: n, t: state.t, r: state.r, has: new Uint8Array(n).fill(1), channels: new Float32Array(0), hasChannel: new Uint8Array(0) };
    this.rootClaim = { active: false, owner: '', position: new Float64Array(3), heading: 0 };
    this.morphTargets = morphTargets;
    this.morphWeights = state.morphs;
    const nParams = plan.params.names.length;
    this.current = new Float64Array(nParams);
    this.target = new Float64Array(nParams);
    this.chorIndex = new Map(plan.choreographers.map((ch, i) => [ch.nodeId, i] as const));
    this.paramIndex = new Map(plan.params.names.map((name, i) => [name, i] as const));
    this.types = plan.choreographers.map((ch) => {
      const t = registry.choreographers.get(ch.type);
      if (t === undefined) throw new Error(`[workers] unknown choreographer type "${ch.type}"`);
      return t;
    });
    this.statuses = plan.choreographers.map(() => undefined);
    this.bypassed = new Uint8Array(plan.choreographers.length);
  }

  update(): Pose {
    throw new Error('[workers] a mirrored coordinator is updated by its pose worker');
  }

  paramNames(): readonly string[] { return this.plan.params.names; }
  choreographerIds(): readonly string[] { return this.plan.choreographers.map((ch) => ch.nodeId); }

  private setTarget(name: string, value: number, now: boolean): boolean {
    const i = this.paramIndex.get(name);
    if (i === undefined || !Number.isFinite(value)) return false;
    const v = Math.min(this.plan.params.hi[i], Math.max(this.plan.params.lo[i], value));
    this.target[i] = v;
    if (now) this.current[i] = v;
    this.ops.push({ c: this.c, k: 'param', i, v, now });
    return true;
  }

  setParam(name: string, target: number): boolean { return this.setTarget(name, target, false); }
  setParamNow(name: string, value: number): boolean { return this.setTarget(name, value, true); }
  getParam(name: string): number { const i = this.paramIndex.get(name); return i === undefined ? NaN : this.current[i]; }
  getParamTarget(name: string): number { const i = this.paramIndex.get(name); return i === undefined ? NaN : this.target[i]; }

  send(id: string, message: Message): boolean {
    const c = this.chorIndex.get(id);
    if (c === undefined) return false;
    const checked = checkMessage(this.types[c], id, message);
    if ('diagnostic' in checked) { this.report(checked.diagnostic); return false; }
    this.ops.push({ c: this.c, k: 'send', to: id, m: checked.message });
    return true;
  }

  broadcast(message: Message): void { this.ops.push({ c: this.c, k: 'broadcast', m: message }); }

  subscribe(listener: (message: Message) => void): () => void {
    this.listeners = [...this.listeners, listener];
    return () => { this.listeners = this.listeners.filter((l) => l !== listener); };
  }

  diagnostics(): readonly Diagnostic[] { return this.reported; }
  clearDiagnostics(): void { this.reported.length = 0; }
  /** Provenance shares stay in the worker (the editor's monitor runs in one thread). */
  shareOf(): Float32Array | undefined { return undefined; }
  /** Passivity is not mirrored (the pose worker's choreographers alone know it). */
  isPassive(): boolean { return false; }
  /** Shadows live in the pose worker: a mirror has none. */
  shadowOf(): undefined { return undefined; }
  isBypassed(id: string): boolean { const c = this.chorIndex.get(id); return c !== undefined && this.bypassed[c] === 1; }
  status(id: string): string | undefined { const c = this.chorIndex.get(id); return c === undefined ? undefined : this.statuses[c]; }

  snapshot(): CoordinatorSnapshot {
    throw new Error('[workers] snapshot a mirrored coordinator through its world (world.snapshot())');
  }

  restore(): void {
    throw new Error('[workers] restore a mirrored coordinator through its world (world.restore())');
  }

  /** Nothing to free here: the coordinator and its native objects live in the worker. */
  dispose(): void {}

  private report(d: Diagnostic): void {
    if (this.reported.length >= MAX_COORDINATOR_DIAGNOSTICS) this.reported.shift();
    this.reported.push(d);
  }

  /** Takes in what the worker wrote for this character after a frame (shared memory). */
  absorb(): void {
    const s = this.state, n = this.current.length;
    for (let p = 0; p < n; p++) { this.current[p] = s.params[p]; this.target[p] = s.params[n + p]; }
    const claim = this.rootClaim;
    claim.active = s.flags[0] === 1;
    for (let k = 0; k < 3; k++) claim.position[k] = s.claim[k];
    claim.heading = s.claim[3];
  }

  setStatus(j: number, status: string | null): void { this.statuses[j] = status ?? undefined; }
  setBypassed(j: number, bypassed: 0 | 1): void { this.bypassed[j] = bypassed; }
  addDiagnostic(d: Diagnostic): void { this.report(d); }

  /** Hands a broadcast the worker's coordinator delivered to the listeners. */
  hear(m: Message): void {
    const ls = this.listeners;
    for (let i = 0; i < ls.length; i++) ls[i](m);
  }
}
