/** The face choreographer. */
export * from './face.ts';
export { findFaceRig, normalizeFaceName, type FaceRig } from './face-rig.ts';
