/**
 * Import of the files users already have: glTF/GLB, VRM 0.x and 1.0, VRM animation, into
 * SkeletonDef + ClipDef, with the bone mapping onto the canonical humanoid and the
 * normalization (upright, +Z, metres). Bytes in, data out: no file system, no DOM, no three.js.
 */
export { importGltf, fileStem } from './import-gltf.ts';
export { importVrma } from './import-vrma.ts';
export { mapHumanoid } from './map-humanoid.ts';
export { humanoidIndices } from './mapping-result.ts';
export { standingHeight } from './normalize.ts';
export { BONE_NAME_TABLE, parseBoneName, tokenizeBoneName, sidedBone, isPairedKind } from './bone-names.ts';
export type { BoneKind, BoneNameEntry, ParsedBoneName } from './bone-names.ts';
export { estimateBodyFrame, frameToCanonical, axisName } from './body-frame.ts';
export type { BodyFrame, BoneIndices } from './body-frame.ts';
export { createRig } from './rig.ts';
export { readMorphTargetNames, readVrmExpressionNames } from './morph-targets.ts';
export type { Rig } from './rig.ts';
export { CORE_BONES, DEFAULT_IMPORT_OPTIONS } from './types.ts';
export type {
  AxisName, HumanoidMapping, ImportFailure, ImportOptions, ImportReport, ImportResult, ImportSuccess, MappingMethod,
} from './types.ts';
export { buildInspectReport } from './inspect-report.ts';
export type { InspectReport } from './inspect-report.ts';
