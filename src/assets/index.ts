/**
 * Assets: the built-in humanoid and its clips, import of glTF/VRM/VRMA, BVH and FBX,
 * retargeting, and one character's clip library from many files.
 */
export * from './humanoid/index.ts';
export * from './clips/index.ts';
export * from './import/index.ts';
export * from './bvh/index.ts';
export * from './fbx/index.ts';
export * from './retarget/index.ts';
export * from './merge/index.ts';
