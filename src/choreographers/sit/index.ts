/** The sit choreographer. */
export * from './sit.ts';
