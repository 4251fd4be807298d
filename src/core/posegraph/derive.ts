/**
 * Automatic derivation of a pose graph from a set of choreographers (ADAPT section 4.5,
 * DESIGN.md section 4). Each choreographer's joint mask gives its depth (the most parent
 * links from the hips to any joint it affects) and coverage (how many joints it affects);
 * specificity = depth / coverage. Sorted by ascending specificity, broad choreographers
 * come first and specific ones last, so the specific ones have the last word in a chain of
 * two-input blends. The result is a suggestion that the author edits in the editor.
 */
import { DEFAULT_EPSILON } from '../pose/index.ts';
import { maskCoverage, maskDepth, type SkeletonDef } from '../skeleton/index.ts';
import type { ChoreographerKind } from '../coordinator/choreographer.ts';
import {
  POSEGRAPH_SCHEMA_VERSION, type ParamDef, type PoseGraphDef, type PoseGraphEdge, type PoseGraphNode,
} from './schema.ts';

/**
 * Default of every derived weight parameter: the blend epsilon e (`DEFAULT_EPSILON`, 0.001)
 * of DESIGN.md section 3. A derived graph thus starts showing the broadest choreographer alone, with
 * every later one blended in at e (and, being below the level-of-detail threshold, bypassed)
 * until the author or a behavior raises its weight toward 1 - e.
 */
export const DERIVED_WEIGHT_DEFAULT = DEFAULT_EPSILON;

/** One choreographer to analyse: its id and the joints it affects on the skeleton. */
export interface ChoreographerMaskEntry {
  readonly id: string;
  /** Its choreographer type name; carried for the caller, not used by the analysis. */
  readonly type?: string;
  /** 1 per joint it affects; one entry per skeleton joint. */
  readonly mask: Uint8Array;
}

/** The analysis of one choreographer (ADAPT section 4.5). */
export interface ChoreographerAnalysis {
  readonly id: string;
  /** Largest number of parent links from the hips to any joint in its mask (0 if empty). */
  readonly depth: number;
  /** Number of joints in its mask. */
  readonly coverage: number;
  /** depth / coverage; Infinity for an empty mask, which thus sorts last. */
  readonly specificity: number;
}

/** A choreographer to place in a derived graph. */
export interface DeriveEntry {
  /** Node id in the derived graph. */
  readonly id: string;
  /** Registered choreographer type name. */
  readonly choreographer: string;
  readonly kind: ChoreographerKind;
  /** Its joints on the skeleton (typically the type's `defaultJoints`, or the node's list). */
  readonly mask: Uint8Array;
  /** Node params, copied (deeply) into the node. */
  readonly params?: object;
  /** Node joint list, copied into the node when given (else the type's default joints apply). */
  readonly joints?: readonly string[];
}

/** A derived graph and its chain order (the start first, then the rest by specificity). */
export interface DerivedPoseGraph {
  readonly graph: PoseGraphDef;
  readonly order: ChoreographerAnalysis[];
}

function checkMask(skeleton: SkeletonDef, entry: ChoreographerMaskEntry): void {
  const n = skeleton.parents.length;
  if (entry.mask.length !== n) {
    throw new Error(`[posegraph] the mask of "${entry.id}" has ${entry.mask.length} entries; the skeleton has ${n} joints`);
  }
}

/**
 * Depth, coverage and specificity of each entry, in the input order. Throws (a programmer
 * error) when a mask's length is not the skeleton's joint count. Bind-time: allocates.
 */
export function analyseChoreographers(entries: readonly ChoreographerMaskEntry[], skeleton: SkeletonDef): ChoreographerAnalysis[] {
  return entries.map((entry) => {
    checkMask(skeleton, entry);
    const depth = maskDepth(skeleton, entry.mask);
    const coverage = maskCoverage(entry.mask);
    return { id: entry.id, depth, coverage, specificity: coverage === 0 ? Infinity : depth / coverage };
  });
}

/**
 * Indices of `analyses` by ascending specificity; equal specificities keep the input order
 * (Array.prototype.sort is stable, and the index breaks ties explicitly anyway).
 */
export function specificityOrder(analyses: readonly ChoreographerAnalysis[]): number[] {
  return analyses
    .map((_, i) => i)
    .sort((a, b) => {
      const sa = analyses[a].specificity;
      const sb = analyses[b].specificity;
      return sa < sb ? -1 : sa > sb ? 1 : a - b;
    });
}

/** A parameter name for `id`: `w_<id>` with characters a name cannot hold replaced by `_`. */
function paramName(id: string, taken: Set<string>): string {
  return uniqueName(`w_${id.replace(/[^A-Za-z0-9_]/g, '_')}`, taken);
}

function uniqueName(base: string, taken: Set<string>): string {
  let name = base;
  for (let k = 2; taken.has(name); k++) name = `${base}_${k}`;
  taken.add(name);
  return name;
}

function checkEntries(entries: readonly DeriveEntry[]): void {
  if (entries.length === 0) throw new Error('[posegraph] derivePoseGraph needs at least one choreographer');
  const ids = new Set<string>();
  for (const e of entries) {
    if (ids.has(e.id)) throw new Error(`[posegraph] derivePoseGraph: duplicate choreographer id "${e.id}"`);
    ids.add(e.id);
  }
  if (!entries.some((e) => e.kind === 'generator')) {
    throw new Error('[posegraph] derivePoseGraph: a chain must start with a generator, and none was given');
  }
}

function choreographerNode(entry: DeriveEntry): PoseGraphNode {
  const node: PoseGraphNode = { id: entry.id, type: 'choreographer', choreographer: entry.choreographer };
  if (entry.params !== undefined) node.params = structuredClone(entry.params) as Record<string, unknown>;
  if (entry.joints !== undefined) node.joints = [...entry.joints];
  return node;
}

/**
 * Derives a pose graph (ADAPT section 4.5): analyses each entry, orders them by ascending
 * specificity, and chains two-input blends in that order. The chain starts with the first
 * generator in that order (a transformer has no input to start from); the other entries
 * follow in specificity order, transformers that sorted before that generator included.
 * For each next choreographer c, with a new parameter `w_<id>` (default
 * {@link DERIVED_WEIGHT_DEFAULT}):
 *
 * - generator: `blend_k` takes the chain so far at `(1-w_c)` (input 0) and c at `w_c` (input 1);
 * - transformer: the chain so far is c's input, and `blend_k` takes the chain so far at
 *   `(1-w_c)` and c at `w_c`: the bypass blend of the paper's Figure 3.
 *
 * The last blend (or the start alone) feeds the one output node. Blend ids are `blend1`,
 * `blend2`, ... and the output's is `output`; a suffix `_2`, `_3`... avoids a clash with a
 * choreographer id, and parameter names replace characters outside `[A-Za-z0-9_]` by `_`.
 * Throws (programmer errors) on no entries, duplicate ids, no generator or a mask whose
 * length is not the skeleton's. Does not read or change the entries. Bind-time: allocates.
 */
export function derivePoseGraph(entries: readonly DeriveEntry[], skeleton: SkeletonDef): DerivedPoseGraph {
  checkEntries(entries);
  const analyses = analyseChoreographers(entries, skeleton);
  const sorted = specificityOrder(analyses);
  const startAt = sorted.findIndex((i) => entries[i].kind === 'generator');
  const chain = [sorted[startAt], ...sorted.slice(0, startAt), ...sorted.slice(startAt + 1)];

  const taken = new Set(entries.map((e) => e.id));
  const paramNames = new Set<string>();
  const params: Record<string, ParamDef> = {};
  const nodes: PoseGraphNode[] = chain.map((i) => choreographerNode(entries[i]));
  const edges: PoseGraphEdge[] = [];
  let current = entries[chain[0]].id;
  for (let k = 1; k < chain.length; k++) {
    const c = entries[chain[k]];
    const w = paramName(c.id, paramNames);
    params[w] = { default: DERIVED_WEIGHT_DEFAULT };
    const blend = uniqueName(`blend${k}`, taken);
    nodes.push({ id: blend, type: 'blend' });
    if (c.kind === 'transformer') edges.push({ from: current, to: c.id });
    edges.push({ from: current, to: blend, weight: `(1-${w})`, input: 0 });
    edges.push({ from: c.id, to: blend, weight: w, input: 1 });
    current = blend;
  }
  const output = uniqueName('output', taken);
  nodes.push({ id: output, type: 'output' });
  edges.push({ from: current, to: output });

  const graph: PoseGraphDef = { kind: 'posegraph', schemaVersion: POSEGRAPH_SCHEMA_VERSION, params, nodes, edges };
  return { graph, order: chain.map((i) => analyses[i]) };
}
