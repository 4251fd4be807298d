/** The gesture choreographer. */
export * from './gesture.ts';
