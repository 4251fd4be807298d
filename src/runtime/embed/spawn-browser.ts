/** Pose workers as browser module workers (the simulation worker starts them). */
import type { SpawnPoseWorker } from '../workers/worker-pool.ts';

/** Starts a pose worker in a browser. */
export const spawnBrowserPoseWorker: SpawnPoseWorker = () => {
  const w = new Worker(new URL('../workers/pose-worker.browser.ts', import.meta.url), { type: 'module' });
  let exitListener: ((why: string) => void) | undefined;
  w.addEventListener('error', (e) => exitListener?.(e.message || 'the worker failed'));
  return {
    post: (m) => w.postMessage(m),
    onMessage: (listener) => w.addEventListener('message', (e) => listener(e.data)),
    onExit: (listener) => { exitListener = listener; },
    terminate: () => w.terminate(),
  };
};
