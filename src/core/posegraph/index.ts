/** The pose dataflow graph: schema, weight expressions, validation, compile, shares, derivation. */
export * from './schema.ts';
export * from './weight-expr.ts';
export * from './compile.ts';
export * from './shares.ts';
export * from './validate.ts';
export * from './derive.ts';
