/** The clip player choreographer. */
export * from './clip-player.ts';
