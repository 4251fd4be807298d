/**
 * A pose worker's start-up, shared by the browser and Node entries: wait for the init
 * message, load the pose environment (Rapier, the clips), build the host, say ready, then
 * block in the host's Atomics loop until told to stop.
 */
import { loadPoseEnv } from '../scene/standard-env.ts';
import { PoseHost } from './pose-host.ts';
import type { PoseWorkerHello, PoseWorkerInit } from './protocol.ts';

/** The two things a worker does with its port. */
export interface WorkerPort {
  onMessage(listener: (data: unknown) => void): void;
  post(data: PoseWorkerHello): void;
  close(): void;
}

/** Runs a pose worker on `port`. */
export function startPoseWorker(port: WorkerPort): void {
  port.onMessage((data) => {
    const init = data as PoseWorkerInit;
    if (init.kind !== 'init') return;
    loadPoseEnv().then((env) => {
      const host = new PoseHost(init, env, (m) => port.post(m));
      port.post({ kind: 'ready', changes: host.initialChanges() });
      // leave the message handler first, so the ready message goes out before the loop blocks
      setTimeout(() => { host.loop(); port.close(); }, 0);
    }).catch((e: unknown) => port.post({ kind: 'failed', message: e instanceof Error ? e.message : String(e) }));
  });
}
