/** The scene document: schema, migrations, validation and the headless simulation. */
export * from './schema.ts';
export * from './migrations/index.ts';
export * from './validate.ts';
export * from './simulation.ts';
export * from './standard-env.ts';
