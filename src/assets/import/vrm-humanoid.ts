/**
 * The humanoid bone maps that VRM files declare: VRM 0.x (`extensions.VRM.humanoid.humanBones`,
 * an array of { bone, node }), VRM 1.0 (`extensions.VRMC_vrm.humanoid.humanBones`, an object
 * bone -> { node }) and VRM animation (`VRMC_vrm_animation`, shaped like VRM 1.0). VRM 0.x
 * thumb names are moved to VRM 1.0's (its Proximal/Intermediate/Distal thumb is 1.0's
 * Metacarpal/Proximal/Distal). A map that names a missing node, a bone twice or one node
 * for two bones is refused: nothing is imported from it.
 */
import type { GLTF } from '@gltf-transform/core';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { isHumanoidBoneName, type HumanoidBoneName } from '../../core/skeleton/index.ts';

/** A declared map: canonical bone -> node index. */
export interface DeclaredHumanoid {
  readonly format: 'vrm0' | 'vrm1' | 'vrma';
  readonly bones: ReadonlyMap<HumanoidBoneName, number>;
}

/** The declared map (null when the file declares none), or the reasons it is broken. */
export type DeclaredResult =
  | { ok: true; declared: DeclaredHumanoid | null; diagnostics: Diagnostic[] }
  | { ok: false; diagnostics: Diagnostic[] };

const VRM0_THUMBS: Readonly<Record<string, string>> = {
  leftThumbProximal: 'leftThumbMetacarpal', leftThumbIntermediate: 'leftThumbProximal',
  rightThumbProximal: 'rightThumbMetacarpal', rightThumbIntermediate: 'rightThumbProximal',
};

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** Reads the map of extension `ext` ('VRM', 'VRMC_vrm' or 'VRMC_vrm_animation'), checking it. */
function readMap(json: GLTF.IGLTF, ext: 'VRM' | 'VRMC_vrm' | 'VRMC_vrm_animation', nNodes: number): DeclaredResult {
  const format = ext === 'VRM' ? 'vrm0' : ext === 'VRMC_vrm' ? 'vrm1' : 'vrma';
  const base = ['extensions', ext, 'humanoid', 'humanBones'];
  const root = (json.extensions as Record<string, unknown>)[ext];
  const humanoid = isObject(root) ? root.humanoid : undefined;
  const human = isObject(humanoid) ? humanoid.humanBones : undefined;
  const entries: [string, unknown, (string | number)[]][] = [];
  if (format === 'vrm0') {
    if (!Array.isArray(human)) return { ok: false, diagnostics: [diagnostic('import/bad-json', base, 'The VRM 0.x humanoid.humanBones is not an array.')] };
    human.forEach((h, i) => entries.push([isObject(h) ? String(h.bone) : '', isObject(h) ? h.node : undefined, [...base, i]]));
  } else {
    if (!isObject(human)) return { ok: false, diagnostics: [diagnostic('import/bad-json', base, `The ${ext} humanoid.humanBones is not an object.`)] };
    for (const [bone, v] of Object.entries(human)) entries.push([bone, isObject(v) ? v.node : undefined, [...base, bone]]);
  }
  const errors: Diagnostic[] = [];
  const warnings: Diagnostic[] = [];
  const bones = new Map<HumanoidBoneName, number>();
  const owner = new Map<number, string>();
  for (const [rawBone, node, path] of entries) {
    const bone = format === 'vrm0' ? (VRM0_THUMBS[rawBone] ?? rawBone) : rawBone;
    if (!isHumanoidBoneName(bone)) {
      warnings.push(diagnostic('import/vrm-unknown-bone', path, `The humanoid map names "${rawBone}", which is not a VRM bone; it is ignored.`));
      continue;
    }
    if (typeof node !== 'number' || !Number.isInteger(node) || node < 0 || node >= nNodes) {
      errors.push(diagnostic('import/vrm-unknown-node', path, `The humanoid map gives ${rawBone} node ${String(node)}, but the file has nodes 0..${nNodes - 1} only.`));
      continue;
    }
    if (bones.has(bone)) {
      errors.push(diagnostic('import/vrm-duplicate-bone', path, `The humanoid map lists ${rawBone} twice (nodes ${bones.get(bone)} and ${node}).`));
      continue;
    }
    const other = owner.get(node);
    if (other !== undefined) {
      errors.push(diagnostic('import/vrm-shared-node', path, `The humanoid map gives node ${node} to both ${other} and ${rawBone}.`));
      continue;
    }
    bones.set(bone, node);
    owner.set(node, rawBone);
  }
  if (errors.length > 0) return { ok: false, diagnostics: [...errors, ...warnings] };
  return { ok: true, declared: { format, bones }, diagnostics: warnings };
}

/** The VRM humanoid map the file declares, if any (VRM 1.0 is preferred over 0.x). */
export function readDeclaredHumanoid(json: GLTF.IGLTF, nNodes: number): DeclaredResult {
  const ext = isObject(json.extensions) ? json.extensions : {};
  if (ext.VRMC_vrm !== undefined) return readMap(json, 'VRMC_vrm', nNodes);
  if (ext.VRM !== undefined) return readMap(json, 'VRM', nNodes);
  return { ok: true, declared: null, diagnostics: [] };
}

/** The VRM animation's humanoid map; null (with ok) when the file has no VRMC_vrm_animation. */
export function readVrmaHumanoid(json: GLTF.IGLTF, nNodes: number): DeclaredResult {
  const ext = isObject(json.extensions) ? json.extensions : {};
  if (ext.VRMC_vrm_animation === undefined) return { ok: true, declared: null, diagnostics: [] };
  return readMap(json, 'VRMC_vrm_animation', nNodes);
}
