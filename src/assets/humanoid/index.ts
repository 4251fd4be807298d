/** The built-in humanoid: skeleton, mesh, variants and GLB writer (`npm run assets`). */
export * from './proportions.ts';
export * from './skeleton.ts';
export * from './variants.ts';
export * from './mesh-builder.ts';
export * from './humanoid-mesh.ts';
export * from './humanoid-glb.ts';
export * from './builtin-clips.ts';
export * from './build-variant.ts';
export * from './character-manifest.ts';
