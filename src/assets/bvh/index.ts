/** BVH motion import: text in, SkeletonDef + ClipDef + diagnostics out. */
export { importBvh, parseBvh, DEFAULT_BVH_MAX_BYTES, type BvhImportOptions, type BvhResult } from './import-bvh.ts';
export type { BvhDocument, BvhNode, BvhChannel } from './bvh-document.ts';
export { MAX_BVH_DEPTH, MAX_BVH_NODES } from './parse-hierarchy.ts';
export type { EndSitePolicy } from './bvh-to-skeleton.ts';
