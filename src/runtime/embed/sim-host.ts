/**
 * Runs a scene simulation for the embedding runtime, wherever it lives (this thread or the
 * simulation worker): answers requests (protocol.ts), writes each stepped frame into the
 * render buffer, and collects notices (event transitions, tasks that ended, diagnostics).
 */
import type { TaskHandle } from '../../behavior/body/index.ts';
import { createFixedStepLoop } from '../../core/world/index.ts';
import type { SceneSimulation } from '../scene/index.ts';
import type { SimAnswers, SimNotice, SimRequest } from './protocol.ts';
import type { ObjectWriter, RenderBuffer } from './render-buffer.ts';

/** The scene objects the renderer draws: the document's props, then its thrown balls, in order. */
export function sceneObjectCount(doc: { readonly props: readonly unknown[]; readonly throws: readonly unknown[] }): number {
  return doc.props.length + doc.throws.length;
}

/** A simulation with its render buffer. */
export class SimHost implements ObjectWriter {
  private readonly ballIds: readonly string[];
  private logSeen = 0;
  /** Diagnostics already told (the stage's list is not append-only: an affordance's land in the middle). */
  private readonly diagnosticsSeen = new Set<object>();
  private readonly tasks: { character: string; handle: TaskHandle; reported: boolean }[] = [];
  private notices: SimNotice[] = [];

  /** `kill` makes a pose worker crash, for fault-injection tests (absent in one thread). */
  constructor(readonly sim: SceneSimulation, private readonly render: RenderBuffer, throws: readonly { readonly ball: { readonly id: string } }[], private readonly kill?: (worker: number) => boolean) {
    this.ballIds = throws.map((t) => t.ball.id);
    render.reset();
    render.write(sim.frame, sim.world.characters, this);
  }

  /** Props where they are; balls while they fly or rest on the floor (not before the throw, nor after a hit). */
  writeObjects(data: Float32Array, offset: number): void {
    let o = offset;
    const props = this.sim.props.props;
    for (let i = 0; i < props.length; i++, o += 4) {
      const p = props[i].position;
      data[o] = p[0]; data[o + 1] = p[1]; data[o + 2] = p[2]; data[o + 3] = 1;
    }
    for (let i = 0; i < this.ballIds.length; i++, o += 4) {
      const b = this.sim.balls.ball(this.ballIds[i]);
      const shown = b !== undefined && (b.state === 'flying' || b.state === 'landed');
      data[o] = b?.position[0] ?? 0; data[o + 1] = b?.position[1] ?? 0; data[o + 2] = b?.position[2] ?? 0; data[o + 3] = shown ? 1 : 0;
    }
  }

  /** Answers one request (throws for an unknown character: the caller reports it). */
  handle<K extends SimRequest['kind']>(req: Extract<SimRequest, { kind: K }>): SimAnswers[K] {
    const r = req as SimRequest;
    const sim = this.sim;
    switch (r.kind) {
      case 'step': this.step(r.n); return { frame: sim.frame } as SimAnswers[K];
      case 'hash': return { hash: sim.poseHash(), frame: sim.frame } as SimAnswers[K];
      case 'startEvent': return { event: sim.startEvent(r.event, r.args ?? {}, r.priority === undefined ? {} : { priority: r.priority }) } as SimAnswers[K];
      case 'message': sim.message(r.name, r.data ?? {}); return { frame: sim.frame } as SimAnswers[K];
      case 'bodyStart': this.character(r.character); return { diagnostics: sim.bodyStart(r.character, r.capability, r.args ?? {}) } as SimAnswers[K];
      case 'bodyStop': this.character(r.character); return { diagnostics: sim.bodyStop(r.character, r.capability) } as SimAnswers[K];
      case 'bodyState': return { state: this.character(r.character).body.state(r.capability) } as SimAnswers[K];
      case 'killPoseWorker': return { killed: this.kill?.(r.worker) ?? false } as SimAnswers[K];
      case 'actorStart': {
        this.character(r.character);
        const handle = sim.actorStart(r.character, r.capability, r.args ?? {});
        this.tasks.push({ character: r.character, handle, reported: false });
        return { task: handle.id, diagnostics: [...handle.diagnostics] } as SimAnswers[K];
      }
    }
  }

  private character(id: string) {
    const c = this.sim.character(id);
    if (c === undefined) throw new Error(`no character "${id}" in the scene`);
    return c;
  }

  /** Steps n frames and writes the last into the render buffer. */
  step(n: number): void {
    if (n <= 0) return;
    this.sim.step(n);
    this.render.write(this.sim.frame, this.sim.world.characters, this);
    this.collect();
  }

  /** Takes the notices gathered since the last call. */
  takeNotices(): SimNotice[] {
    const out = this.notices;
    this.notices = [];
    return out;
  }

  private collect(): void {
    const log = this.sim.stage.scheduler.log;
    for (; this.logSeen < log.length; this.logSeen++) {
      const e = log[this.logSeen];
      if ('kind' in e && e.kind === 'event') this.notices.push({ kind: 'event', time: e.time, event: e.event, status: e.status, ...(e.reason !== undefined ? { reason: e.reason } : {}) });
    }
    const ds = this.sim.diagnostics();
    if (ds.length > this.diagnosticsSeen.size) {
      for (const d of ds) if (!this.diagnosticsSeen.has(d)) { this.diagnosticsSeen.add(d); this.notices.push({ kind: 'diagnostic', diagnostic: d }); }
    }
    for (const t of this.tasks) {
      const s = t.handle.status();
      if (t.reported || s === 'running') continue;
      t.reported = true;
      const reason = t.handle.reason();
      this.notices.push({ kind: 'task', character: t.character, task: t.handle.id, status: s, ...(reason !== undefined ? { reason } : {}) });
    }
    for (let i = this.tasks.length - 1; i >= 0; i--) if (this.tasks[i].reported) this.tasks.splice(i, 1);
    this.notices.push({ kind: 'frame', frame: this.sim.frame, time: this.sim.time });
  }
}

/** Plays a simulation at 60 Hz of real time: a fixed-step loop, at most 4 steps a tick. */
export interface PlayLoop {
  play(): void;
  pause(): void;
}

/** The play loop of both modes (this thread, or the simulation worker); `flush` hands on the notices of each stepped tick. */
export function createPlayLoop(host: SimHost, flush: () => void): PlayLoop {
  const loop = createFixedStepLoop({ rate: 60, maxStepsPerTick: 4 });
  let timer: ReturnType<typeof setTimeout> | undefined;
  let playing = false;
  const tick = (): void => {
    if (!playing) return;
    const n = loop.tick(performance.now() / 1000);
    host.step(n);
    loop.advance(n);
    if (n > 0) flush();
    timer = setTimeout(tick, 1000 / 120);
  };
  return {
    play() { if (!playing) { playing = true; loop.reset(); tick(); } },
    pause() { playing = false; if (timer !== undefined) clearTimeout(timer); },
  };
}
