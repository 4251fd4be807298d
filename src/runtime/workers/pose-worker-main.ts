/**
 * A pose worker's start-up, shared by the browser and Node entries: wait for the init
 * message, load the pose environment (Rapier, the clips), build the host, say ready, then
 * block in the host's Atomics loop until told to stop.
 */
import { loadPoseEnv } from '../scene/standard-env.ts';
import { PoseHost } from './pose-host.ts';
import { ByteChannel } from './channel.ts';
import { SPARE_GO, SPARE_READY, type PoseSpareInit, type PoseWorkerHello, type PoseWorkerInit, type SpareActivation } from './protocol.ts';

/** The two things a worker does with its port. */
export interface WorkerPort {
  onMessage(listener: (data: unknown) => void): void;
  post(data: PoseWorkerHello): void;
  close(): void;
}

/** Runs a pose worker on `port`: a member (an init message) or a spare (a spare message). */
export function startPoseWorker(port: WorkerPort): void {
  port.onMessage((data) => {
    if ((data as PoseSpareInit).kind === 'spare') { startSpare(data as PoseSpareInit, port); return; }
    const init = data as PoseWorkerInit;
    if (init.kind !== 'init') return;
    loadPoseEnv().then((env) => {
      const host = new PoseHost(init, env, (m) => port.post(m));
      port.post({ kind: 'ready', changes: host.initialChanges() });
      // leave the message handler first, so the ready message goes out before the loop blocks
      setTimeout(() => serve(host, port), 0);
    }).catch(failed(port));
  });
}

/** Runs the host's loop until it is told to stop (or replaced), then closes the port: the worker ends. */
function serve(host: PoseHost, port: WorkerPort): void {
  host.loop();
  port.close();
}

/** Reports a start-up failure to the pool. */
const failed = (port: WorkerPort) => (e: unknown): void => port.post({ kind: 'failed', message: e instanceof Error ? e.message : String(e) });

/** A spare: loads the environment, says SPARE_READY, blocks until activated, then runs as that member. */
function startSpare(spare: PoseSpareInit, port: WorkerPort): void {
  loadPoseEnv().then((env) => {
    const ctrl = new Int32Array(spare.control), b = spare.spareBase;
    const go = Atomics.load(ctrl, b + SPARE_GO); // activated when it moves on from this
    Atomics.store(ctrl, b + SPARE_READY, 1);
    Atomics.notify(ctrl, b + SPARE_READY);
    setTimeout(() => {
      while (Atomics.load(ctrl, b + SPARE_GO) === go) Atomics.wait(ctrl, b + SPARE_GO, go);
      const a = new ByteChannel(spare.activation.buffer, spare.activation.offset, spare.activation.bytes).read() as SpareActivation;
      const m = spare.members[a.member];
      const init: PoseWorkerInit = {
        kind: 'init', scene: a.scene, control: spare.control, controlBase: a.controlBase, state: spare.state, offsets: a.offsets, shapes: a.shapes,
        command: m.command, reply: m.reply, generation: a.generation, ...(a.restore !== undefined ? { restore: a.restore } : {}),
        ...(spare.poseKernel !== undefined ? { poseKernel: spare.poseKernel } : {}),
      };
      serve(new PoseHost(init, env, (msg) => port.post(msg)), port);
    }, 0);
  }).catch(failed(port));
}
