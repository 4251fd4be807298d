/**
 * Morph target (blend shape) names of a glTF / GLB model, for the face choreographer: the
 * names glTF keeps in each mesh's `extras.targetNames` (the convention three.js and Blender
 * follow), read through @gltf-transform/core; and a VRM's expression names (VRM 1.0
 * presets and custom expressions, VRM 0.x blend shape groups). Bytes in, names out; no file
 * system.
 */
import { WebIO } from '@gltf-transform/core';

/**
 * The morph target names of every mesh in a GLB (or a self-contained .gltf as bytes), in
 * mesh order, each name once. Meshes with targets but no names give none. Throws on bytes
 * that are not glTF.
 */
export async function readMorphTargetNames(bytes: Uint8Array): Promise<string[]> {
  const doc = await new WebIO().readBinary(bytes);
  const names: string[] = [];
  const seen = new Set<string>();
  for (const mesh of doc.getRoot().listMeshes()) {
    const extras = mesh.getExtras() as { targetNames?: unknown };
    const list = Array.isArray(extras.targetNames) ? extras.targetNames : [];
    for (const n of list) {
      if (typeof n !== 'string' || seen.has(n)) continue;
      seen.add(n);
      names.push(n);
    }
  }
  return names;
}

/** A VRM 1.0 or 0.x extension as far as expression names go. */
interface VrmExtensions {
  VRMC_vrm?: { expressions?: { preset?: Record<string, unknown>; custom?: Record<string, unknown> } };
  VRM?: { blendShapeMaster?: { blendShapeGroups?: { name?: unknown; presetName?: unknown }[] } };
}

/**
 * The expression names a VRM declares: VRM 1.0 preset names (happy, angry, sad, relaxed,
 * surprised, aa, blink, ...) then custom ones; VRM 0.x blend shape groups by preset name
 * (joy, angry, sorrow, fun, a, blink, ...) or, for an unknown preset, their own name. None
 * for a file without a VRM extension. The face choreographer matches them like morph target
 * names when the app lists them among the character's morph targets.
 */
export async function readVrmExpressionNames(bytes: Uint8Array): Promise<string[]> {
  const { json } = await new WebIO().binaryToJSON(bytes);
  const ext = (json.extensions ?? {}) as VrmExtensions;
  const names: string[] = [];
  const add = (n: unknown): void => { if (typeof n === 'string' && n !== '' && !names.includes(n)) names.push(n); };
  const v1 = ext.VRMC_vrm?.expressions;
  if (v1) {
    for (const k of Object.keys(v1.preset ?? {})) add(k);
    for (const k of Object.keys(v1.custom ?? {})) add(k);
  }
  for (const g of ext.VRM?.blendShapeMaster?.blendShapeGroups ?? []) {
    add(typeof g.presetName === 'string' && g.presetName !== '' && g.presetName !== 'unknown' ? g.presetName : g.name);
  }
  return names;
}
