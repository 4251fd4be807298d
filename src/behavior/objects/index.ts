/** Smart objects and affordances (issue 6): data state machines over Actors, with occupancy. */
export * from './schema.ts';
export * from './expr.ts';
export * from './validate.ts';
export * from './object-world.ts';
export * from './library.ts';
export * from './hand-over.ts';
export * from './leaf.ts';
