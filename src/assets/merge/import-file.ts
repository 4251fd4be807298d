/**
 * Import of any file the importers read, chosen by its extension: .glb .gltf .vrm (glTF),
 * .vrma (VRM animation), .bvh (motion capture), .fbx (Mixamo and others). Every format
 * comes back as the same {@link ImportResult}, so a report, a retarget or a merge covers
 * them all. Bytes in, data out: the same code in Node and in the browser.
 */
import { importBvh } from '../bvh/index.ts';
import { importFbx } from '../fbx/index.ts';
import {
  DEFAULT_IMPORT_OPTIONS, fileStem, humanoidIndices, importGltf, importVrma, mapHumanoid, standingHeight,
  type ImportOptions, type ImportResult,
} from '../import/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';

/** The extensions {@link importFile} reads, lower case with the dot. */
export const IMPORT_EXTENSIONS = ['.glb', '.gltf', '.vrm', '.vrma', '.bvh', '.fbx'] as const;

/** The extension of a file name, lower case with the dot ('' without one). */
export function fileExtension(fileName: string): string {
  const base = fileName.split(/[\\/]/).pop() ?? fileName;
  const dot = base.lastIndexOf('.');
  return dot > 0 ? base.slice(dot).toLowerCase() : '';
}

/**
 * A BVH import shaped like a glTF one: the BVH importer's skeleton and clip, its humanoid
 * map, and a report (BVH files are read in their own units and up axis, so the correction
 * is the identity).
 */
export function importBvhFile(text: string, name: string, maxBytes?: number): ImportResult {
  const r = importBvh(text, { name, ...(maxBytes !== undefined ? { maxBytes } : {}) });
  if (!r.ok) return { ok: false, diagnostics: [...r.diagnostics] };
  const mapping = mapHumanoid(r.skeleton);
  const skeleton = { ...r.skeleton, humanoid: humanoidIndices(r.skeleton, mapping) };
  const height = standingHeight(skeleton, mapping);
  return {
    ok: true, skeleton, clips: [r.clip], mapping,
    report: {
      format: 'bvh', heightM: height, originalHeight: height, rescaled: false, scale: 1, units: 'm', upAxis: '+Y',
      correction: { rotation: [0, 0, 0, 1], scale: 1, offset: [0, 0, 0] },
      sourceUpAxis: '+Y', forwardAxis: '+Z', facingFrom: 'default', armAngleDeg: NaN, restPose: 'unknown',
      lacks: mapping.lacks, nJoints: skeleton.jointNames.length,
    },
    diagnostics: [...r.diagnostics, ...mapping.diagnostics],
  };
}

/**
 * Imports `bytes` as the format its `fileName`'s extension names. An extension no importer
 * reads gives `merge/unsupported-file`; everything else is the importer's own result.
 * Never throws.
 */
export async function importFile(bytes: Uint8Array, fileName: string, options: ImportOptions = {}): Promise<ImportResult> {
  const ext = fileExtension(fileName);
  const opts = { ...options, fileName };
  switch (ext) {
    case '.glb': case '.gltf': case '.vrm': return importGltf(bytes, opts);
    case '.vrma': return importVrma(bytes, opts);
    case '.fbx': return importFbx(bytes, opts);
    case '.bvh': {
      const cap = options.maxBytes ?? DEFAULT_IMPORT_OPTIONS.maxBytes;
      // refused before decoding: a file over the cap is never turned into a string
      if (bytes.length > cap) {
        return { ok: false, diagnostics: [diagnostic('bvh/too-large', [], `"${fileName}" is ${bytes.length} bytes, over the BVH size cap of ${cap} bytes.`)] };
      }
      return importBvhFile(new TextDecoder().decode(bytes), fileStem(fileName) ?? 'bvh', cap);
    }
    default:
      return {
        ok: false,
        diagnostics: [diagnostic('merge/unsupported-file', [], `"${fileName}" is no file import reads (${ext || 'no extension'}): expected ${IMPORT_EXTENSIONS.join(', ')}.`)],
      };
  }
}
