/** The aim offset choreographer. */
export * from './aim-offset.ts';
