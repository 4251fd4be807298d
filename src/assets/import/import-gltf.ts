/**
 * glTF / GLB / VRM import: bytes in, SkeletonDef + clips + humanoid mapping out, the same in
 * Node and in the browser. The pipeline, step by step: container, node forest, declared VRM
 * map, joint set, rest pose in the file frame, bone mapping, normalization (upright, facing
 * +Z, metres), the corrected skeleton, then the clips baked with the same correction.
 * Expected failures come back as diagnostics; nothing half-imported is returned.
 */
import { diagnostic, hasErrors, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { HumanoidBoneName, SkeletonDef } from '../../core/skeleton/index.ts';
import { bakeJointWorld, createBakeScratch, IDENTITY_CORRECTION, localFromWorld, type Correction } from './bake.ts';
import { buildClips } from './build-clips.ts';
import { readGltfContainer, type GltfContainer } from './gltf-container.ts';
import { selectJoints, type JointSet } from './joint-set.ts';
import { mapHumanoid } from './map-humanoid.ts';
import { humanoidIndices } from './mapping-result.ts';
import { axisName, snapToAxis } from './body-frame.ts';
import { buildNodeGraph, computeWorldAffine, worldRotation, type NodeGraph } from './node-graph.ts';
import { computeNormalization } from './normalize.ts';
import { DEFAULT_IMPORT_OPTIONS, type AxisName, type HumanoidMapping, type ImportOptions, type ImportResult } from './types.ts';
import { readDeclaredHumanoid, type DeclaredHumanoid } from './vrm-humanoid.ts';

/** The file name without folders and extension. */
export function fileStem(fileName: string | undefined): string | undefined {
  if (!fileName) return undefined;
  const base = fileName.split(/[\\/]/).pop() ?? fileName;
  const dot = base.lastIndexOf('.');
  return dot > 0 ? base.slice(0, dot) : base;
}

/** Joint-space skeleton of `joints` under `correction`; null when a transform is not finite. */
export function bakeSkeleton(graph: NodeGraph, joints: JointSet, correction: Correction, humanoid: Partial<Record<HumanoidBoneName, number>>): SkeletonDef | null {
  const n = joints.nodes.length;
  const scratch = createBakeScratch(graph, joints);
  bakeJointWorld(graph, joints, graph.t, graph.r, graph.s, correction, scratch);
  const restT = new Float32Array(3 * n), restR = new Float32Array(4 * n);
  for (let j = 0; j < n; j++) localFromWorld(joints.parents, scratch.p, scratch.q, j, restT, 3 * j, restR, 4 * j);
  for (let i = 0; i < restT.length; i++) if (!Number.isFinite(restT[i])) return null;
  for (let i = 0; i < restR.length; i++) if (!Number.isFinite(restR[i])) return null;
  return { jointNames: [...joints.names], parents: joints.parents, restT, restR, humanoid };
}

/** World positions (file frame) of the mesh-less leaf nodes under the head joint, not joints themselves. */
function headEnds(graph: NodeGraph, joints: JointSet, headJoint: number | undefined): Float64Array | undefined {
  if (headJoint === undefined) return undefined;
  const scratch = createBakeScratch(graph, joints);
  const order = Int32Array.from(graph.order);
  const world = scratch.world;
  // full world pass (end nodes are not in joints.needed)
  bakeJointWorld(graph, { ...joints, needed: order }, graph.t, graph.r, graph.s, IDENTITY_CORRECTION, scratch);
  const out: number[] = [];
  const stack = [...graph.children[joints.nodes[headJoint]]];
  while (stack.length > 0) {
    const v = stack.pop() as number;
    if (joints.jointOfNode[v] >= 0) continue;
    if (graph.children[v].length === 0 && !graph.hasMesh[v]) out.push(world[12 * v + 9], world[12 * v + 10], world[12 * v + 11]);
    for (const c of graph.children[v]) stack.push(c);
  }
  return out.length > 0 ? Float64Array.from(out) : undefined;
}

/** The up axis in the frame of the node above the skeleton's root joint (see ImportReport.sourceUpAxis). */
function sourceUpAxis(graph: NodeGraph, joints: JointSet, up: readonly [number, number, number]): AxisName {
  const root = joints.parents.indexOf(-1);
  const parentNode = root >= 0 ? graph.parent[joints.nodes[root]] : -1;
  if (parentNode < 0) return axisName(snapToAxis([up[0], up[1], up[2]]));
  const scratch = createBakeScratch(graph, joints);
  computeWorldAffine(graph, Int32Array.from(graph.order), graph.t, graph.r, graph.s, scratch.world);
  const q = new Float64Array(4);
  worldRotation(scratch.world, parentNode, q, 0);
  // conj(q) * up
  const x = -q[0], y = -q[1], z = -q[2], w = q[3];
  const tx = 2 * (y * up[2] - z * up[1]), ty = 2 * (z * up[0] - x * up[2]), tz = 2 * (x * up[1] - y * up[0]);
  return axisName(snapToAxis([up[0] + w * tx + y * tz - z * ty, up[1] + w * ty + z * tx - x * tz, up[2] + w * tz + x * ty - y * tx]));
}

/** The declared map in joint names. */
function declaredNames(declared: DeclaredHumanoid | null, joints: JointSet): Record<string, string> | undefined {
  if (!declared) return undefined;
  const out: Record<string, string> = {};
  for (const [bone, node] of declared.bones) {
    const j = joints.jointOfNode[node];
    if (j >= 0) out[bone] = joints.names[j];
  }
  return out;
}

/** The shared tail of glTF and VRMA import: map, normalize, bake skeleton and clips. */
export function finishImport(
  c: GltfContainer, graph: NodeGraph, joints: JointSet, declared: Record<string, string> | undefined,
  format: 'glb' | 'gltf' | 'vrm0' | 'vrm1' | 'vrma', options: ImportOptions, diagnostics: Diagnostic[],
  mapOverride?: (raw: SkeletonDef) => HumanoidMapping, nodeFilter?: Uint8Array,
): ImportResult {
  const raw = bakeSkeleton(graph, joints, IDENTITY_CORRECTION, {});
  if (!raw) return { ok: false, diagnostics: [...diagnostics, diagnostic('import/bad-transform', ['nodes'], 'The rest pose has a transform that is not finite (a zero scale?).')] };
  const mapping = mapOverride ? mapOverride(raw) : mapHumanoid(raw, declared);
  diagnostics.push(...mapping.diagnostics);
  const rawHead = humanoidIndices(raw, mapping).head;
  const norm = computeNormalization(raw, mapping, { heightM: options.heightM, headEnds: headEnds(graph, joints, rawHead) });
  diagnostics.push(...norm.diagnostics);
  if (graph.negativeScale) diagnostics.push(diagnostic('import/negative-scale', ['nodes'], 'A node scale mirrors its subtree; the import keeps rotations proper, so that part may come out mirrored.'));
  const skeleton = bakeSkeleton(graph, joints, norm.correction, {});
  if (!skeleton) return { ok: false, diagnostics: [...diagnostics, diagnostic('import/bad-transform', ['nodes'], 'The normalized rest pose is not finite.')] };
  const withHumanoid: SkeletonDef = { ...skeleton, humanoid: humanoidIndices(skeleton, mapping) };
  const clips = buildClips(c, graph, joints, norm.correction, {
    fps: options.fps, fallbackFps: DEFAULT_IMPORT_OPTIONS.fps, maxClipS: options.maxClipS ?? DEFAULT_IMPORT_OPTIONS.maxClipS,
    fileStem: fileStem(options.fileName), nodeFilter,
  }, diagnostics);
  if (hasErrors(diagnostics)) return { ok: false, diagnostics };
  return {
    ok: true, skeleton: withHumanoid, clips, mapping,
    report: { format, ...norm.report, sourceUpAxis: sourceUpAxis(graph, joints, norm.up), lacks: mapping.lacks, nJoints: joints.nodes.length },
    diagnostics,
  };
}

/** The first steps of every glTF-based import: the container within the size cap, then its node graph. */
export async function readNodeGraph(
  bytes: Uint8Array, options: ImportOptions,
): Promise<{ ok: true; container: GltfContainer; graph: NodeGraph } | { ok: false; diagnostics: Diagnostic[] }> {
  const read = await readGltfContainer(bytes, options.maxBytes ?? DEFAULT_IMPORT_OPTIONS.maxBytes);
  if (!read.ok) return read;
  const built = buildNodeGraph(read.container.json);
  if (!built.ok) return built;
  return { ok: true, container: read.container, graph: built.graph };
}

async function importGltfUnsafe(bytes: Uint8Array, options: ImportOptions): Promise<ImportResult> {
  const read = await readNodeGraph(bytes, options);
  if (!read.ok) return read;
  const c = read.container;
  const graph = read.graph;
  const vrm = readDeclaredHumanoid(c.json, graph.n);
  if (!vrm.ok) return { ok: false, diagnostics: vrm.diagnostics };
  const diagnostics: Diagnostic[] = [...vrm.diagnostics];
  const extra = vrm.declared ? [...vrm.declared.bones.values()] : [];
  const selected = selectJoints(c.json, graph, extra);
  if (!selected.ok) return { ok: false, diagnostics: [...diagnostics, ...selected.diagnostics] };
  const format = vrm.declared ? vrm.declared.format : c.isBinary ? 'glb' : 'gltf';
  return finishImport(c, graph, selected.joints, declaredNames(vrm.declared, selected.joints), format, options, diagnostics);
}

/**
 * Imports a .glb, .gltf (buffers embedded as data: URIs) or .vrm (0.x or 1.0) file.
 * The skeleton comes from the skin covering the most joints, stands +Y up facing +Z in
 * metres, and carries the humanoid mapping in `humanoid`; every animation becomes a clip.
 * Never throws: bad input gives `{ ok: false, diagnostics }`.
 */
export async function importGltf(bytes: Uint8Array, options: ImportOptions = {}): Promise<ImportResult> {
  try {
    return await importGltfUnsafe(bytes, options);
  } catch (e) {
    return { ok: false, diagnostics: [diagnostic('import/failed', [], `The file could not be imported: ${e instanceof Error ? e.message : String(e)}`)] };
  }
}
