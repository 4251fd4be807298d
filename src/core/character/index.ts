/** Capability bindings of a character type (DESIGN.md section 7): schema, validation, runner. */
export * from './capability-schema.ts';
export * from './validate-capabilities.ts';
export * from './capability-runner.ts';
