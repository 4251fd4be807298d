/**
 * A parsed BVH hierarchy as a SkeletonDef in metres, Y up: rest rotations are the identity
 * (BVH rests are offsets only), End Sites are dropped or kept as leaf joints, and a root that
 * carries its own position channels over a zero OFFSET is lifted so that the rest skeleton
 * stands on y = 0 (its lowest point, End Sites included, on the floor; the importer then
 * refines that height from the motion). Import-time code: allocates.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import type { BvhNode } from './bvh-document.ts';
import { toModel, type BvhFrame } from './bvh-frame.ts';

/** What the BVH reader does with End Sites. */
export type EndSitePolicy = 'drop' | 'keep';

/** A skeleton and, for each BVH node, its joint index (-1 for a dropped End Site). */
export interface BvhSkeleton {
  readonly jointNames: string[];
  readonly parents: Int16Array;
  readonly restT: Float32Array;
  readonly restR: Float32Array;
  readonly nodeToJoint: Int32Array;
  /** Per joint: 1 for a kept End Site. */
  readonly endSiteMask: Uint8Array;
  /** Roots whose rest height was free (zero OFFSET, all three position channels). */
  readonly liftableRoots: number[];
  readonly diagnostics: Diagnostic[];
}

/** True when the node sets all three of its position components from channels. */
export function hasFullPosition(node: BvhNode): boolean {
  const c = node.channels;
  return c.includes(0) && c.includes(1) && c.includes(2);
}

/** Model-space rest positions of every node (before any lift), in metres. */
function modelRest(nodes: readonly BvhNode[], frame: BvhFrame): Float64Array {
  const local = new Float64Array(3 * nodes.length);
  const world = new Float64Array(3 * nodes.length);
  for (let i = 0; i < nodes.length; i++) {
    const o = nodes[i].offset;
    toModel(frame, o[0], o[1], o[2], local, 3 * i);
    const p = nodes[i].parent;
    for (let a = 0; a < 3; a++) world[3 * i + a] = local[3 * i + a] + (p >= 0 ? world[3 * p + a] : 0);
  }
  return world;
}

/** Joint names with duplicates renamed `<name>_2`, `_3`, ... and a warning for each. */
function uniqueNames(names: readonly string[], lines: readonly number[], diagnostics: Diagnostic[]): string[] {
  const seen = new Set<string>();
  return names.map((name, i) => {
    if (!seen.has(name)) { seen.add(name); return name; }
    let k = 2;
    while (seen.has(`${name}_${k}`)) k++;
    const renamed = `${name}_${k}`;
    seen.add(renamed);
    diagnostics.push(diagnostic('bvh/duplicate-name', ['line', lines[i]], `A second joint "${name}" (line ${lines[i]}) was renamed "${renamed}".`));
    return renamed;
  });
}

/** Builds the skeleton (without its humanoid map) from the parsed nodes. */
export function buildBvhSkeleton(nodes: readonly BvhNode[], frame: BvhFrame, endSites: EndSitePolicy): BvhSkeleton {
  const diagnostics: Diagnostic[] = [];
  const nodeToJoint = new Int32Array(nodes.length).fill(-1);
  const kept: number[] = [];
  for (let i = 0; i < nodes.length; i++) {
    if (nodes[i].isEndSite && endSites === 'drop') continue;
    nodeToJoint[i] = kept.length;
    kept.push(i);
  }
  const n = kept.length;
  const parents = new Int16Array(n);
  const restT = new Float32Array(3 * n);
  const restR = new Float32Array(4 * n);
  const scratch = new Float64Array(3);
  for (let j = 0; j < n; j++) {
    const node = nodes[kept[j]];
    parents[j] = node.parent >= 0 ? nodeToJoint[node.parent] : -1;
    toModel(frame, node.offset[0], node.offset[1], node.offset[2], scratch, 0);
    restT[3 * j] = scratch[0]; restT[3 * j + 1] = scratch[1]; restT[3 * j + 2] = scratch[2];
    restR[4 * j + 3] = 1;
  }
  const endSiteMask = new Uint8Array(n);
  for (let j = 0; j < n; j++) endSiteMask[j] = nodes[kept[j]].isEndSite ? 1 : 0;
  const liftableRoots = liftRoots(nodes, frame, nodeToJoint, restT);
  const nEndSites = nodes.reduce((s, node) => s + (node.isEndSite ? 1 : 0), 0);
  if (nEndSites > 0) {
    diagnostics.push(diagnostic('bvh/end-sites', [], endSites === 'drop'
      ? `${nEndSites} End Sites were dropped (they carry no channels); import with endSites: 'keep' to keep them as leaf joints.`
      : `${nEndSites} End Sites were kept as leaf joints named "<parent>_end".`));
  }
  const jointNames = uniqueNames(kept.map((i) => nodes[i].name), kept.map((i) => nodes[i].line), diagnostics);
  return { jointNames, parents, restT, restR, nodeToJoint, endSiteMask, liftableRoots, diagnostics };
}

/**
 * Lifts each root whose OFFSET is zero and whose position comes from channels so that its
 * subtree's lowest rest point (End Sites included) sits on y = 0, a first guess that the
 * motion may correct (bvh-floor.ts). Writes `restT`; returns those roots' joint indices.
 */
function liftRoots(nodes: readonly BvhNode[], frame: BvhFrame, nodeToJoint: Int32Array, restT: Float32Array): number[] {
  const lifted: number[] = [];
  const world = modelRest(nodes, frame);
  const rootOf = new Int32Array(nodes.length);
  const lowest = new Float64Array(nodes.length).fill(Infinity);
  for (let i = 0; i < nodes.length; i++) {
    const p = nodes[i].parent;
    rootOf[i] = p >= 0 ? rootOf[p] : i;
    const r = rootOf[i];
    if (world[3 * i + 1] < lowest[r]) lowest[r] = world[3 * i + 1];
  }
  for (let i = 0; i < nodes.length; i++) {
    const node = nodes[i];
    if (node.parent >= 0 || !hasFullPosition(node)) continue;
    if (node.offset[0] !== 0 || node.offset[1] !== 0 || node.offset[2] !== 0) continue;
    if (nodeToJoint[i] < 0) continue;
    lifted.push(nodeToJoint[i]);
    if (lowest[i] < 0) restT[3 * nodeToJoint[i] + 1] = -lowest[i];
  }
  return lifted;
}

/** The finished SkeletonDef from a built skeleton and its humanoid map. */
export function toSkeletonDef(s: BvhSkeleton, humanoid: SkeletonDef['humanoid']): SkeletonDef {
  return { jointNames: s.jointNames, parents: s.parents, restT: s.restT, restR: s.restR, humanoid };
}
