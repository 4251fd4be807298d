/** The scene document: schema and validation. */
export * from './scene-schema.ts';
export * from './validate-scene.ts';
