/** Choreographer types, the standard registry and the demo scene. */
export * from './clip-player/index.ts';
export * from './aim-offset/index.ts';
export * from './locomotion/index.ts';
export * from './gesture/index.ts';
export * from './sit/index.ts';
export * from './jump/index.ts';
export * from './face/index.ts';
export * from './gaze/index.ts';
export * from './reach/index.ts';
export * from './physical-reaction/index.ts';
export * from './standard-registry.ts';
export * from './demo-clips.ts';
export * from './demo-world.ts';
