/** Skeletons: definitions, canonical humanoid names, masks and forward kinematics. */
export * from './humanoid-bones.ts';
export * from './skeleton-def.ts';
export * from './masks.ts';
export * from './fk.ts';
export * from './reference-humanoid.ts';
