/**
 * FBX import (Mixamo's download format, and other 7.x files, binary or ASCII): three.js's
 * FBXLoader reads the file (fbx-loader-adapter.ts, the only three.js code here), its bones
 * and clips are written as an in-memory GLB with the file's unit on a root node
 * (fbx-to-gltf.ts), and the glTF importer does the rest: upright, facing +Z, metres, the
 * humanoid mapping (Mixamo names with the `mixamorig:` prefix arrive flattened, `mixamorigHips`,
 * as FBXLoader sanitizes node names), the rest pose and the clips. A file cut short is
 * refused before FBXLoader sees it (fbx-container.ts). Never throws.
 */
import { importGltf, DEFAULT_IMPORT_OPTIONS, type ImportOptions, type ImportResult } from '../import/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { checkFbxContainer } from './fbx-container.ts';
import { readFbxScene } from './fbx-loader-adapter.ts';
import { fbxSceneToGltf, toGlbBytes } from './fbx-to-gltf.ts';

/** FBX's own unit when a file does not say: centimetres (UnitScaleFactor 1), as Mixamo writes. */
export const FBX_DEFAULT_UNIT_SCALE_FACTOR = 1;

function sizeText(n: number): string {
  return n >= 1024 * 1024 ? `${(n / (1024 * 1024)).toFixed(1)} MiB (${n} bytes)` : n >= 1024 ? `${(n / 1024).toFixed(1)} KiB (${n} bytes)` : `${n} bytes`;
}

/**
 * Imports an FBX file. `options` as for glTF (`maxBytes` caps the FBX file; `heightM`
 * overrides the height). The report's format is 'fbx'; the file's unit is applied before
 * the height check, so a Mixamo character in centimetres keeps its own height.
 */
export async function importFbx(bytes: Uint8Array, options: ImportOptions = {}): Promise<ImportResult> {
  const name = options.fileName ? `"${options.fileName}"` : 'The FBX file';
  const cap = options.maxBytes ?? DEFAULT_IMPORT_OPTIONS.maxBytes;
  if (bytes.byteLength > cap) {
    return { ok: false, diagnostics: [diagnostic('import/too-large', [], `${name} is ${sizeText(bytes.byteLength)}, over the import cap of ${sizeText(cap)}.`)] };
  }
  const cut = checkFbxContainer(bytes, name);
  if (cut) return { ok: false, diagnostics: [cut] };
  const read = readFbxScene(bytes);
  if (!read.ok) {
    return { ok: false, diagnostics: [diagnostic('fbx/unreadable', [], `${name} could not be read by FBXLoader: ${read.message}`)] };
  }
  const scene = read.scene;
  if (scene.skinJoints.length === 0) {
    return { ok: false, diagnostics: [diagnostic('fbx/no-bones', [], `${name} has no bones (no LimbNode models and no skin clusters), so no skeleton to import.`)] };
  }
  const usf = scene.unitScaleFactor ?? FBX_DEFAULT_UNIT_SCALE_FACTOR;
  const notes: Diagnostic[] = [
    diagnostic('fbx/units', ['GlobalSettings', 'UnitScaleFactor'], scene.unitScaleFactor === null
      ? `${name} gives no UnitScaleFactor; read as centimetres (FBX's default), x${usf / 100} to metres.`
      : `${name} has UnitScaleFactor ${usf} (${usf === 1 ? 'centimetres' : usf === 100 ? 'metres' : `${usf} cm per unit`}): lengths x${usf / 100} to metres.`),
  ];
  if (scene.nTextures > 0) notes.push(diagnostic('fbx/textures-skipped', [], `${scene.nTextures} texture(s) in ${name} were not loaded: import reads the skeleton and the clips.`));
  const { json, bin } = fbxSceneToGltf(scene, usf / 100);
  const glb = toGlbBytes(json, bin);
  const r = await importGltf(glb, { ...options, maxBytes: Math.max(cap, glb.byteLength) });
  if (!r.ok) return r;
  return { ...r, report: { ...r.report, format: 'fbx' }, diagnostics: [...notes, ...r.diagnostics] };
}
