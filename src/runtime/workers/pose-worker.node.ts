/** The pose worker's entry under Node worker_threads. */
import { parentPort } from 'node:worker_threads';
import { startPoseWorker } from './pose-worker-main.ts';

const port = parentPort;
if (port === null) throw new Error('[pose worker] not started as a worker thread');
startPoseWorker({
  onMessage: (listener) => port.on('message', listener),
  post: (data) => port.postMessage(data),
  close: () => port.close(),
});
