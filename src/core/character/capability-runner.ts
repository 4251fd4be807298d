/**
 * Runs a character type's capability bindings against its coordinator: starting a
 * capability sends its messages and moves its parameters; its reactions fire on broadcasts
 * and statuses; stopping runs its stop steps. The Body of DESIGN.md section 7 stands on this;
 * so does the viewer's sit / stand / push buttons. Not per-frame critical: `update` only
 * compares a few status strings for the capabilities that are active.
 */
import type { Coordinator, Message } from '../coordinator/index.ts';
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import type { CapabilityBinding, CapabilityBindings, CapabilityStep } from './capability-schema.ts';

/** Argument values by name. */
export type CapabilityArgs = Readonly<Record<string, unknown>>;

/** A runner's active capabilities as plain data. */
export type CapabilityRunnerSnapshot = readonly {
  readonly name: string;
  readonly args: CapabilityArgs;
  readonly fired: Uint8Array;
  readonly outcome: CapabilityOutcome;
  readonly updates: number;
}[];

/** How an active capability stands, from its `report` choreographer's status. */
export type CapabilityOutcome = 'idle' | 'running' | 'success' | 'failure';

interface Active {
  readonly binding: CapabilityBinding;
  readonly args: CapabilityArgs;
  /** Per reaction: 1 once it has fired. */
  readonly fired: Uint8Array;
  outcome: CapabilityOutcome;
  /**
   * Calls of `update` since the start. Broadcasts delivered in the first frame after the
   * start (together with the start's own messages) were made before it (a jump's
   * `jumpEnded` from the jump before), so reactions take broadcasts only from the next.
   */
  updates: number;
}

/** Replaces every "$arg" string in `value` by the argument's value. */
function substitute(value: unknown, args: CapabilityArgs): unknown {
  if (typeof value === 'string' && value.startsWith('$')) return Object.hasOwn(args, value.slice(1)) ? args[value.slice(1)] : value;
  if (Array.isArray(value)) return value.map((v) => substitute(v, args));
  if (value !== null && typeof value === 'object') {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, substitute(v, args)]));
  }
  return value;
}

/** True when `v` is a value of the argument type. */
function argMatches(type: string, v: unknown): boolean {
  if (type === 'string') return typeof v === 'string';
  if (type === 'number') return typeof v === 'number' && Number.isFinite(v);
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

/** A character's capabilities over its coordinator. */
export class CapabilityRunner {
  private readonly active = new Map<string, Active>();
  private readonly unsubscribe: () => void;

  constructor(private readonly coordinator: Coordinator, private readonly bindings: CapabilityBindings) {
    this.unsubscribe = coordinator.subscribe((m) => this.onBroadcast(m));
  }

  /** The capability names this character has. */
  names(): string[] {
    return Object.keys(this.bindings);
  }

  /**
   * Starts a capability (replacing a running one of the same name). Returns the problems:
   * an unknown capability, a missing or mistyped argument, a message a choreographer refused.
   */
  start(name: string, args: CapabilityArgs = {}): Diagnostic[] {
    const binding = Object.hasOwn(this.bindings, name) ? this.bindings[name] : undefined;
    if (binding === undefined) return [diagnostic('capability/unknown', ['capabilities', name], `this character has no capability "${name}"; it has ${this.names().join(', ') || 'none'}`)];
    for (const [arg, type] of Object.entries(binding.args)) {
      if (!argMatches(type, args[arg])) return [diagnostic('capability/bad-argument', ['capabilities', name, 'args', arg], `"${name}" needs ${arg} as a ${type}`)];
    }
    const entry: Active = { binding, args, fired: new Uint8Array(binding.on.length), outcome: 'running', updates: 0 };
    this.active.set(name, entry);
    return this.run(binding.start, args, ['capabilities', name, 'start']);
  }

  /** Stops a capability: runs its stop steps (whether or not it was active). */
  stop(name: string): Diagnostic[] {
    const binding = Object.hasOwn(this.bindings, name) ? this.bindings[name] : undefined;
    if (binding === undefined) return [diagnostic('capability/unknown', ['capabilities', name], `this character has no capability "${name}"`)];
    const args = this.active.get(name)?.args ?? {};
    this.active.delete(name);
    return this.run(binding.stop, args, ['capabilities', name, 'stop']);
  }

  /** The outcome of a capability's last start (idle when never started or stopped). */
  outcome(name: string): CapabilityOutcome {
    return this.active.get(name)?.outcome ?? 'idle';
  }

  /**
   * Checks status reactions and outcomes. Call it after each coordinator update, never
   * between a start and the next update: the start's messages are delivered (and the
   * choreographer's status moves on) during that update, and a status left over from an
   * earlier request (sit's "done" when StandUp follows SitDown) would otherwise count.
   */
  update(): void {
    for (const entry of this.active.values()) {
      entry.updates++;
      const b = entry.binding;
      for (let i = 0; i < b.on.length; i++) {
        const r = b.on[i];
        if (entry.fired[i] === 1 || !('status' in r)) continue;
        if (this.coordinator.status(r.status.node) === r.status.is) {
          entry.fired[i] = 1;
          this.run(r.do, entry.args, []);
        }
      }
      if (b.report !== undefined && entry.outcome === 'running') {
        const s = this.coordinator.status(b.report) ?? '';
        if (b.succeedOn.includes(s)) entry.outcome = 'success';
        else if (b.failOn.includes(s)) entry.outcome = 'failure';
      }
    }
  }

  /** The active capabilities as plain data (for a world snapshot). */
  snapshot(): CapabilityRunnerSnapshot {
    return [...this.active].map(([name, e]) => ({ name, args: structuredClone(e.args), fired: e.fired.slice(), outcome: e.outcome, updates: e.updates }));
  }

  /** Puts the active capabilities back as a snapshot had them. */
  restore(snapshot: CapabilityRunnerSnapshot): void {
    this.active.clear();
    for (const s of snapshot) {
      const binding = Object.hasOwn(this.bindings, s.name) ? this.bindings[s.name] : undefined;
      if (binding === undefined) continue;
      this.active.set(s.name, { binding, args: structuredClone(s.args), fired: s.fired.slice(), outcome: s.outcome, updates: s.updates });
    }
  }

  /** Stops listening to the coordinator. */
  dispose(): void {
    this.unsubscribe();
  }

  private onBroadcast(m: Message): void {
    for (const entry of this.active.values()) {
      if (entry.updates === 0) continue;
      const on = entry.binding.on;
      for (let i = 0; i < on.length; i++) {
        const r = on[i];
        if (entry.fired[i] === 0 && 'broadcast' in r && r.broadcast === m.type) {
          entry.fired[i] = 1;
          this.run(r.do, entry.args, []);
        }
      }
    }
  }

  private run(steps: readonly CapabilityStep[], args: CapabilityArgs, path: (string | number)[]): Diagnostic[] {
    const out: Diagnostic[] = [];
    const c = this.coordinator;
    steps.forEach((step, i) => {
      if ('send' in step) {
        const before = c.diagnostics().length;
        if (!c.send(step.send.to, { type: step.send.type, data: substitute(step.send.data ?? {}, args) })) {
          const reported = c.diagnostics();
          out.push(reported.length > before ? reported[reported.length - 1] : diagnostic('capability/unknown-node', [...path, i], `no choreographer "${step.send.to}"`));
        }
      } else if ('raise' in step) {
        c.setParam(step.raise, this.bound(step.raise, 'hi'));
      } else if ('lower' in step) {
        c.setParam(step.lower, this.bound(step.lower, 'lo'));
      } else {
        c.setParam(step.set, step.value);
      }
    });
    return out;
  }

  /** A parameter's upper or lower bound from the compiled plan. */
  private bound(name: string, which: 'hi' | 'lo'): number {
    const p = this.coordinator.plan.params;
    const i = p.names.indexOf(name);
    return i < 0 ? 0 : p[which][i];
  }
}
