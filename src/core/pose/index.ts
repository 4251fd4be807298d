/** Pose buffers, the n-way blend and parameter smoothing. */
export * from './pose.ts';
export * from './blend.ts';
export * from './karcher.ts';
export * from './smoothing.ts';
export * from './wasm/index.ts';
export * from './crossfade.ts';
