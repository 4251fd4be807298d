/**
 * Step 3 of import: which nodes become joints. The skin whose joints cover the most nodes
 * (the first on a tie), joined by every other skin that shares a joint with it, plus any
 * extra nodes (a VRM's declared humanoid bones). Joints are ordered depth-first over the node
 * forest, so parents always come before children; each joint's parent is its nearest
 * ancestor that is also a joint, and the nodes in between are baked into it.
 */
import type { GLTF } from '@gltf-transform/core';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { NodeGraph } from './node-graph.ts';

/** The joints chosen from the node graph. */
export interface JointSet {
  /** Node index of joint j. */
  readonly nodes: Int32Array;
  /** Parent joint of joint j, or -1: parents before children. */
  readonly parents: Int16Array;
  /** Unique joint names (node names; `node<i>` for unnamed ones; `_2`, `_3` for repeats). */
  readonly names: readonly string[];
  /** Node -> joint index, or -1. */
  readonly jointOfNode: Int32Array;
  /** The nodes whose world transform a joint depends on (ancestors and joints), parents first. */
  readonly needed: Int32Array;
}

/** The joint set, or why there is none. */
export type JointSetResult = { ok: true; joints: JointSet } | { ok: false; diagnostics: Diagnostic[] };

/** Most joints a SkeletonDef holds (parents are an Int16Array). */
export const MAX_JOINTS = 32767;

/** Joint name for each node: the node's name made unique. */
function uniqueNames(graph: NodeGraph, nodes: readonly number[]): string[] {
  const used = new Set<string>();
  const out: string[] = [];
  for (const i of nodes) {
    const base = graph.names[i] ?? `node${i}`;
    let name = base;
    for (let k = 2; used.has(name); k++) name = `${base}_${k}`;
    used.add(name);
    out.push(name);
  }
  return out;
}

/** The node sets of every skin, each checked. */
function skinJointSets(json: GLTF.IGLTF, n: number): Set<number>[] | Diagnostic {
  const skins = (json.skins ?? []) as unknown[];
  const sets: Set<number>[] = [];
  for (let s = 0; s < skins.length; s++) {
    const skin = skins[s] as GLTF.ISkin | null;
    const joints = skin && typeof skin === 'object' ? (skin.joints as unknown) : undefined;
    if (!Array.isArray(joints) || joints.length === 0) return diagnostic('import/bad-skin', ['skins', s, 'joints'], `skins[${s}] lists no joints.`);
    const set = new Set<number>();
    for (const j of joints) {
      if (typeof j !== 'number' || !Number.isInteger(j) || j < 0 || j >= n) return diagnostic('import/bad-skin', ['skins', s, 'joints'], `skins[${s}] lists joint ${String(j)}, which is not a node.`);
      set.add(j);
    }
    sets.push(set);
  }
  return sets;
}

/**
 * Picks the joints. `extraNodes` (already checked to be node indices) join the set.
 * `requireSkin` false lets a file without skins through when `extraNodes` is not empty.
 */
export function selectJoints(json: GLTF.IGLTF, graph: NodeGraph, extraNodes: readonly number[] = [], requireSkin = true): JointSetResult {
  const sets = skinJointSets(json, graph.n);
  if (!Array.isArray(sets)) return { ok: false, diagnostics: [sets] };
  if (sets.length === 0 && (requireSkin || extraNodes.length === 0)) {
    return { ok: false, diagnostics: [diagnostic('import/no-skin', ['skins'], 'The file has no skin: there is no skeleton to import (a static mesh, or a file of animation only).')] };
  }
  const chosen = new Set<number>(extraNodes);
  if (sets.length > 0) {
    let best = 0;
    for (let s = 1; s < sets.length; s++) if (sets[s].size > sets[best].size) best = s;
    for (const j of sets[best]) chosen.add(j);
    for (let s = 0; s < sets.length; s++) {
      if (s === best) continue;
      let shares = false;
      for (const j of sets[s]) if (sets[best].has(j)) { shares = true; break; }
      if (shares) for (const j of sets[s]) chosen.add(j);
    }
  }
  if (chosen.size > MAX_JOINTS) {
    return { ok: false, diagnostics: [diagnostic('import/too-many-joints', ['skins'], `The skeleton has ${chosen.size} joints; at most ${MAX_JOINTS} fit a SkeletonDef.`)] };
  }
  const nodes: number[] = [];
  for (let k = 0; k < graph.order.length; k++) if (chosen.has(graph.order[k])) nodes.push(graph.order[k]);
  const jointOfNode = new Int32Array(graph.n).fill(-1);
  for (let j = 0; j < nodes.length; j++) jointOfNode[nodes[j]] = j;
  const parents = new Int16Array(nodes.length);
  const neededSet = new Uint8Array(graph.n);
  for (let j = 0; j < nodes.length; j++) {
    let p = graph.parent[nodes[j]];
    while (p >= 0 && jointOfNode[p] < 0) p = graph.parent[p];
    parents[j] = p >= 0 ? jointOfNode[p] : -1;
    for (let a = nodes[j]; a >= 0 && !neededSet[a]; a = graph.parent[a]) neededSet[a] = 1;
  }
  const needed: number[] = [];
  for (let k = 0; k < graph.order.length; k++) if (neededSet[graph.order[k]]) needed.push(graph.order[k]);
  return {
    ok: true,
    joints: { nodes: Int32Array.from(nodes), parents, names: uniqueNames(graph, nodes), jointOfNode, needed: Int32Array.from(needed) },
  };
}
