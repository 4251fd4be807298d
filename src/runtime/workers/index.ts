/** Pose workers: the split world (coordinators in a pool of workers) and its parts. */
export * from './shared-state.ts';
export * from './channel.ts';
export * from './protocol.ts';
export * from './coordinator-mirror.ts';
export * from './pose-host.ts';
export * from './split-world.ts';
export * from './worker-pool.ts';
