/**
 * VRM animation (.vrma) import: a glTF with no mesh whose `VRMC_vrm_animation` extension
 * maps humanoid bones to nodes. The skeleton is those nodes alone, named by their canonical
 * bones (nodes between them are baked in), so the clips are keyed on canonical bone names
 * and bind to any mapped humanoid. Normalized like a character (upright, +Z, metres).
 */
import { diagnostic } from '../../core/diagnostics/index.ts';
import { finishImport, readNodeGraph } from './import-gltf.ts';
import { selectJoints } from './joint-set.ts';
import { mapHumanoid } from './map-humanoid.ts';
import type { ImportOptions, ImportResult } from './types.ts';
import { readVrmaHumanoid } from './vrm-humanoid.ts';

async function importVrmaUnsafe(bytes: Uint8Array, options: ImportOptions): Promise<ImportResult> {
  const read = await readNodeGraph(bytes, options);
  if (!read.ok) return read;
  const c = read.container;
  const graph = read.graph;
  const vrma = readVrmaHumanoid(c.json, graph.n);
  if (!vrma.ok) return { ok: false, diagnostics: vrma.diagnostics };
  if (!vrma.declared || vrma.declared.bones.size === 0) {
    return { ok: false, diagnostics: [...vrma.diagnostics, diagnostic('import/no-humanoid', ['extensions', 'VRMC_vrm_animation'], 'The file has no VRMC_vrm_animation humanoid bones: it is not a VRM animation.')] };
  }
  const boneOfNode = new Map<number, string>();
  for (const [bone, node] of vrma.declared.bones) boneOfNode.set(node, bone);
  const selected = selectJoints({ ...c.json, skins: [] }, graph, [...boneOfNode.keys()], false);
  if (!selected.ok) return { ok: false, diagnostics: [...vrma.diagnostics, ...selected.diagnostics] };
  const names = Array.from(selected.joints.nodes, (node) => boneOfNode.get(node) as string);
  const joints = { ...selected.joints, names };
  const declared: Record<string, string> = {};
  for (const name of names) declared[name] = name;
  return finishImport(c, graph, joints, declared, 'vrma', options, [...vrma.diagnostics], (raw) => mapHumanoid(raw, declared));
}

/**
 * Imports a VRM animation: one clip per glTF animation, on canonical bone names, with the
 * file's own duration. Never throws: bad input gives `{ ok: false, diagnostics }`.
 */
export async function importVrma(bytes: Uint8Array, options: ImportOptions = {}): Promise<ImportResult> {
  try {
    return await importVrmaUnsafe(bytes, options);
  } catch (e) {
    return { ok: false, diagnostics: [diagnostic('import/failed', [], `The VRM animation could not be imported: ${e instanceof Error ? e.message : String(e)}`)] };
  }
}
