/** FBX import through three.js's FBXLoader (Mixamo's download format), in Node and in the browser. */
export { importFbx, FBX_DEFAULT_UNIT_SCALE_FACTOR } from './import-fbx.ts';
export { readFbxScene } from './fbx-loader-adapter.ts';
export { fbxSceneToGltf, toGlbBytes, FBX_UNIT_NODE } from './fbx-to-gltf.ts';
export type { FbxScene, FbxNode, FbxTrack, FbxClip, FbxSceneResult } from './fbx-scene.ts';
