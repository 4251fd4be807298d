/** Assets: the built-in humanoid and its clips, import of glTF/VRM/VRMA and BVH, retargeting. */
export * from './humanoid/index.ts';
export * from './clips/index.ts';
export * from './import/index.ts';
export * from './bvh/index.ts';
export * from './retarget/index.ts';
