/** Choreographer types, the standard registry and the demo scene. */
export * from './clip-player/index.ts';
export * from './aim-offset/index.ts';
export * from './standard-registry.ts';
export * from './demo-clips.ts';
export * from './demo-world.ts';
