/**
 * The simulation worker (mode 'shared'): navigation and behavior here, coordinators in its
 * pose workers, frames into the shared render buffer. It answers the runtime's requests
 * (protocol.ts) and, while playing, steps at 60 Hz of real time (a fixed-step loop; at most
 * 4 steps per tick). Atomics.wait may block here, which the page's main thread may not.
 */
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf } from '../scene/index.ts';
import { createSplitWorld } from '../workers/index.ts';
import type { SimRequest } from './protocol.ts';
import { RenderBuffer } from './render-buffer.ts';
import { createPlayLoop, SimHost, sceneObjectCount, type PlayLoop } from './sim-host.ts';
import { spawnBrowserPoseWorker } from './spawn-browser.ts';

/** Messages the page sends. */
export type SimWorkerInput =
  | { readonly kind: 'init'; readonly doc: unknown; readonly workers: number; readonly render: SharedArrayBuffer; readonly joints: readonly number[]; readonly workerTimeoutMs?: number }
  | { readonly kind: 'request'; readonly id: number; readonly request: SimRequest }
  | { readonly kind: 'play' } | { readonly kind: 'pause' } | { readonly kind: 'dispose' };

const scope = globalThis as unknown as { onmessage: ((e: { data: SimWorkerInput }) => void) | null; postMessage(data: unknown): void; close(): void };
let host: SimHost | undefined;
let player: PlayLoop | undefined;

const flush = (): void => { if (host) scope.postMessage({ kind: 'notices', notices: host.takeNotices() }); };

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
        player = createPlayLoop(host, flush);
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
    player?.play();
  } else if (m.kind === 'pause') {
    player?.pause();
  } else if (m.kind === 'dispose') {
    player?.pause();
    host?.sim.dispose();
    host = undefined;
    scope.postMessage({ kind: 'disposed' });
    scope.close();
  }
};
