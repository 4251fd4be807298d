/**
 * The simulation worker (mode 'shared'): navigation and behavior here, coordinators in its
 * pose workers, frames into the shared render buffer. It answers the runtime's requests
 * (protocol.ts) and, while playing, steps at 60 Hz of real time (a fixed-step loop; at most
 * 4 steps per tick). Atomics.wait may block here, which the page's main thread may not.
 */
import { createFixedStepLoop } from '../../core/world/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf } from '../scene/index.ts';
import { createSplitWorld } from '../workers/index.ts';
import type { SimRequest } from './protocol.ts';
import { RenderBuffer } from './render-buffer.ts';
import { SimHost, sceneObjectCount } from './sim-host.ts';
import { spawnBrowserPoseWorker } from './spawn-browser.ts';

/** Messages the page sends. */
export type SimWorkerInput =
  | { readonly kind: 'init'; readonly doc: unknown; readonly workers: number; readonly render: SharedArrayBuffer; readonly joints: readonly number[]; readonly workerTimeoutMs?: number }
  | { readonly kind: 'request'; readonly id: number; readonly request: SimRequest }
  | { readonly kind: 'play' } | { readonly kind: 'pause' } | { readonly kind: 'dispose' };

const scope = globalThis as unknown as { onmessage: ((e: { data: SimWorkerInput }) => void) | null; postMessage(data: unknown): void; close(): void };
let host: SimHost | undefined;
let playing = false;
let timer: ReturnType<typeof setTimeout> | undefined;
const loop = createFixedStepLoop({ rate: 60, maxStepsPerTick: 4 });

const flush = (): void => { if (host) scope.postMessage({ kind: 'notices', notices: host.takeNotices() }); };
const tick = (): void => {
  if (!playing || host === undefined) return;
  const n = loop.tick(performance.now() / 1000);
  host.step(n);
  loop.advance(n);
  if (n > 0) flush();
  timer = setTimeout(tick, 1000 / 120);
};

scope.onmessage = (e) => {
  const m = e.data;
  if (m.kind === 'init') {
    void (async () => {
      try {
        const env = await loadStandardEnv();
        const v = validateSceneDocument(m.doc, env.validation);
        if (!v.ok) throw new Error(`invalid scene: ${v.diagnostics[0].code}: ${v.diagnostics[0].message}`);
        const world = await createSplitWorld(worldSceneOf(v.scene), env.simulation, {
          workers: m.workers, spawn: spawnBrowserPoseWorker, ...(m.workerTimeoutMs !== undefined ? { timeoutMs: m.workerTimeoutMs } : {}),
          onRecover: (w, why) => scope.postMessage({ kind: 'notices', notices: [{ kind: 'diagnostic', diagnostic: { code: 'runtime/worker-restarted', severity: 'warning', path: ['workers', w], message: `pose worker ${w} was lost (${why}) and restarted; its characters were restored` } }] }),
        });
        host = new SimHost(createSceneSimulation(v.scene, v.library, env.simulation, world), new RenderBuffer(m.render, m.joints, sceneObjectCount(v.scene)), v.scene.throws, (w) => world.killWorker(w));
        scope.postMessage({ kind: 'ready', workers: world.threads, poseKernel: world.poseKernel });
      } catch (err) {
        scope.postMessage({ kind: 'failed', message: err instanceof Error ? err.message : String(err) });
      }
    })();
  } else if (m.kind === 'request') {
    try {
      if (host === undefined) throw new Error('the simulation is not ready');
      const value = host.handle(m.request);
      scope.postMessage({ kind: 'answer', id: m.id, value });
      flush();
    } catch (err) {
      scope.postMessage({ kind: 'answer', id: m.id, error: err instanceof Error ? err.message : String(err) });
    }
  } else if (m.kind === 'play') {
    if (!playing) { playing = true; loop.reset(); tick(); }
  } else if (m.kind === 'pause') {
    playing = false;
    if (timer !== undefined) clearTimeout(timer);
  } else if (m.kind === 'dispose') {
    playing = false;
    if (timer !== undefined) clearTimeout(timer);
    host?.sim.dispose();
    host = undefined;
    scope.postMessage({ kind: 'disposed' });
    scope.close();
  }
};
