/** The three.js AnimationMixer adapter choreographer. */
export * from './three-mixer.ts';
export { createThreeBones, toThreeClip, type ThreeBones } from './three-clips.ts';
