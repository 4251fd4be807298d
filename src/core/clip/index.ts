/** Clips: definitions, libraries, binding and sampling. */
export * from './clip-def.ts';
export * from './sample.ts';
