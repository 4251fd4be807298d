/** The reach choreographer. */
export * from './reach-params.ts';
export * from './reach-limits.ts';
export * from './reach.ts';
