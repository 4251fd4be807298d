/** The pose worker's entry in a browser (a module worker). */
import { startPoseWorker } from './pose-worker-main.ts';

const scope = globalThis as unknown as { onmessage: ((e: { data: unknown }) => void) | null; postMessage(data: unknown): void; close(): void };
startPoseWorker({
  onMessage: (listener) => { scope.onmessage = (e) => listener(e.data); },
  post: (data) => scope.postMessage(data),
  close: () => scope.close(),
});
