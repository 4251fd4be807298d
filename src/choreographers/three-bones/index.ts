/** The bone hierarchy the three.js adapters drive. */
export * from './three-bones.ts';
