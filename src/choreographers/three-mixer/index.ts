/** The three.js AnimationMixer adapter choreographer. */
export * from './three-mixer.ts';
export { toThreeClip } from './three-clips.ts';
export { createThreeBones, type ThreeBones } from '../three-bones/index.ts';
