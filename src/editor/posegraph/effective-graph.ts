/**
 * The graph the runtime should run, given the editor's solo and mute flags (kept in
 * `layout`, which the runtime never reads). Every choreographer node stays in the result,
 * so that capabilities naming one still bind; what changes is weights and wiring.
 *
 * - Solo: for each soloed node, its shortest path to the output (fewest edges; ties by
 *   edge order). Into every blend on such a path, the path's edge gets weight 1 and every
 *   other input weight 0, so the soloed node has the last word at full weight; a joint
 *   it does not own falls to the blend's first owning input, as always (DESIGN.md 3).
 * - Mute, applied after solo: a muted filter or probe is taken out and its input passes
 *   straight on (a probe stops broadcasting). A muted choreographer or blend contributes
 *   weight 0 to every blend it enters; where a muted transformer feeds a non-blend
 *   directly, a bypass blend takes its input at weight 1 and it at weight 0. A muted node
 *   whose pose is the only input of a non-blend and that has no input of its own (a
 *   generator feeding a transformer) keeps feeding it: there is nothing to pass through.
 *
 * The flags are dropped from `layout`. Without any flag the graph itself comes back.
 */
import type { PoseGraphDef, PoseGraphEdge, PoseGraphNode } from '../../core/posegraph/index.ts';
import { editorLayout, hasSoloOrMute, isMuted, isSolo } from './editor-layout.ts';
import { uniqueNodeId } from './node-edits.ts';

interface Work {
  nodes: PoseGraphNode[];
  edges: PoseGraphEdge[];
  readonly types: Map<string, PoseGraphNode['type']>;
}

/** Edge indices of the shortest path from `start` to `goal`, or null when there is none. */
function shortestPath(edges: readonly PoseGraphEdge[], start: string, goal: string): number[] | null {
  const via = new Map<string, number>([[start, -1]]);
  const queue = [start];
  for (let head = 0; head < queue.length; head++) {
    const v = queue[head];
    if (v === goal) {
      const path: number[] = [];
      for (let e = via.get(v) ?? -1; e >= 0; e = via.get(edges[e].from) ?? -1) path.push(e);
      return path.reverse();
    }
    edges.forEach((e, i) => {
      if (e.from !== v || via.has(e.to)) return;
      via.set(e.to, i);
      queue.push(e.to);
    });
  }
  return null;
}

function applySolo(graph: PoseGraphDef, work: Work): void {
  const output = graph.nodes.find((n) => n.type === 'output');
  if (output === undefined) return;
  const onPath = new Set<number>();
  for (const node of graph.nodes) {
    if (!isSolo(graph, node.id) || node.type === 'output') continue;
    for (const e of shortestPath(work.edges, node.id, output.id) ?? []) onPath.add(e);
  }
  const blends = new Set<string>();
  for (const e of onPath) if (work.types.get(work.edges[e].to) === 'blend') blends.add(work.edges[e].to);
  work.edges = work.edges.map((e, i) => (blends.has(e.to) ? { ...e, weight: onPath.has(i) ? 1 : 0 } : e));
}

/** Takes out a muted filter or probe with one input: its out-edges come from its input. */
function passThrough(work: Work, id: string, input: PoseGraphEdge): void {
  work.edges = work.edges.flatMap((e) => (e === input ? [] : e.from === id ? [{ ...e, from: input.from }] : [e]));
  work.nodes = work.nodes.filter((n) => n.id !== id);
}

/** Silences a muted choreographer or blend: weight 0 into blends, a bypass where it feeds a non-blend. */
function silence(work: Work, id: string, input: PoseGraphEdge | undefined): void {
  const added: PoseGraphEdge[] = [];
  work.edges = work.edges.map((e) => {
    if (e.from !== id) return e;
    if (work.types.get(e.to) === 'blend') return { ...e, weight: 0 };
    if (input === undefined || work.types.get(id) !== 'choreographer') return e;
    const bypass = uniqueNodeId(new Set(work.types.keys()), `${id}_muted`);
    work.types.set(bypass, 'blend');
    work.nodes.push({ id: bypass, type: 'blend' });
    added.push({ from: input.from, to: bypass, weight: 1, input: 0 }, { from: id, to: bypass, weight: 0, input: 1 });
    return { ...e, from: bypass };
  });
  work.edges.push(...added);
}

function applyMute(graph: PoseGraphDef, work: Work): void {
  for (const node of graph.nodes) {
    if (!isMuted(graph, node.id) || node.type === 'output') continue;
    const inputs = work.edges.filter((e) => e.to === node.id);
    const input = inputs.length === 1 ? inputs[0] : undefined;
    if ((node.type === 'filter' || node.type === 'probe') && input !== undefined) passThrough(work, node.id, input);
    else silence(work, node.id, input);
  }
}

/** Drops the flags, and the entries of ids that are not nodes of the result. */
function plainLayout(graph: PoseGraphDef, nodes: readonly PoseGraphNode[]): PoseGraphDef['layout'] {
  if (graph.layout === undefined) return undefined;
  const layout = editorLayout(graph);
  const ids = new Set(nodes.map((n) => n.id));
  const out: NonNullable<PoseGraphDef['layout']> = {};
  for (const id of Object.keys(layout)) if (ids.has(id)) out[id] = { x: layout[id].x, y: layout[id].y };
  return out;
}

/**
 * The graph the runtime runs for `graph` with its solo and mute flags applied (see the
 * file header). Pure: `graph` is not changed; without flags, `graph` itself is returned.
 */
export function effectiveGraph(graph: PoseGraphDef): PoseGraphDef {
  if (!hasSoloOrMute(graph)) return graph;
  const work: Work = {
    nodes: [...graph.nodes],
    edges: [...graph.edges],
    types: new Map(graph.nodes.map((n) => [n.id, n.type])),
  };
  applySolo(graph, work);
  applyMute(graph, work);
  const layout = plainLayout(graph, work.nodes);
  const { layout: _flags, ...rest } = graph;
  return layout === undefined ? { ...rest, nodes: work.nodes, edges: work.edges } : { ...rest, nodes: work.nodes, edges: work.edges, layout };
}
