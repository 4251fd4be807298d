/** Pose workers as Node worker_threads (headless runs, the scenario script, tests, benches). */
import { Worker } from 'node:worker_threads';
import type { SpawnPoseWorker } from './worker-pool.ts';

/**
 * Starts a pose worker thread. Run from TypeScript sources (scripts, tests), the thread
 * registers tsx first (a worker's entry file is not seen by loaders given in execArgv).
 */
export const spawnNodePoseWorker: SpawnPoseWorker = () => {
  const fromSources = import.meta.url.endsWith('.ts');
  const w = new Worker(new URL(fromSources ? './pose-worker.node-tsx.mjs' : './pose-worker.node.js', import.meta.url));
  let exitListener: ((why: string) => void) | undefined;
  w.on('error', (e) => exitListener?.(e.message));
  w.on('exit', (code) => exitListener?.(`exited with code ${code}`));
  return {
    post: (m) => w.postMessage(m),
    onMessage: (listener) => { w.on('message', listener); },
    onExit: (listener) => { exitListener = listener; },
    terminate: () => { void w.terminate(); },
  };
};
