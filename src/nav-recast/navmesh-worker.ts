/**
 * The navmesh worker's entry (a module worker): `new Worker(new URL('./navmesh-worker.ts',
 * import.meta.url), { type: 'module' })`, then talk to it with createNavWorkerClient.
 */
import { serveNavWorker, type NavWorkerPort } from './navmesh-worker-protocol.ts';

serveNavWorker(globalThis as unknown as NavWorkerPort);
