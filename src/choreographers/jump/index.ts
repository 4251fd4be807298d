/** The jump choreographer. */
export * from './jump.ts';
