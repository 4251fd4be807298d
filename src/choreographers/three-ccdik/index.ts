/** The three.js CCDIKSolver adapter choreographer. */
export * from './three-ccdik.ts';
