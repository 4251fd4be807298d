/** Parameterized behavior trees (DESIGN.md section 7): schema, node library, validation, runner. */
export * from './schema.ts';
export * from './ports.ts';
export * from './task-runner.ts';
export * from './node-behavior.ts';
export * from './composites.ts';
export * from './decorators.ts';
export * from './leaves.ts';
export * from './registry.ts';
export * from './validate.ts';
export * from './instantiate.ts';
export * from './runner.ts';
export * from './references.ts';
