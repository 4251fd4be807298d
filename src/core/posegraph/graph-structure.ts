/**
 * Graph structure of a pose graph document, shared by validation, compile and derivation:
 * node lookup by id, adjacency over node indices, cycles, reachability and a topological
 * order. Everything here is bind-time code (it allocates) and never throws on a document
 * that passed the schema, however broken its structure.
 */
import type { PoseGraphDef } from './schema.ts';

/**
 * Adjacency of a pose graph over node indices. Only the first node with a given id is
 * indexed (a later duplicate is a diagnostic, not a node). An edge whose endpoints both name
 * indexed nodes is "resolved"; the others appear in no list here except `inputEdges` of a
 * known target, so that input counts do not double-report an edge whose source is unknown.
 */
export interface GraphStructure {
  /** Node id -> index of the first node with that id. */
  readonly indexOf: ReadonlyMap<string, number>;
  /** Per node: indices of the nodes its resolved out-edges lead to, in edge order. */
  readonly succ: readonly (readonly number[])[];
  /** Per node: indices of the nodes its resolved in-edges come from, in edge order. */
  readonly pred: readonly (readonly number[])[];
  /** Per node: indices (into `edges`) of every edge whose `to` names it, in edge order. */
  readonly inputEdges: readonly (readonly number[])[];
  /** Per node: indices (into `edges`) of resolved edges whose `from` names it. */
  readonly outputEdges: readonly (readonly number[])[];
  /** Per edge: [fromIndex, toIndex], -1 where that end names no node. */
  readonly endpoints: readonly (readonly [number, number])[];
}

/** Builds the adjacency of `graph`. Bind-time: allocates. */
export function buildGraphStructure(graph: Pick<PoseGraphDef, 'nodes' | 'edges'>): GraphStructure {
  const n = graph.nodes.length;
  const indexOf = new Map<string, number>();
  for (let i = 0; i < n; i++) {
    const id = graph.nodes[i].id;
    if (!indexOf.has(id)) indexOf.set(id, i);
  }
  const succ: number[][] = [];
  const pred: number[][] = [];
  const inputEdges: number[][] = [];
  const outputEdges: number[][] = [];
  for (let i = 0; i < n; i++) {
    succ.push([]);
    pred.push([]);
    inputEdges.push([]);
    outputEdges.push([]);
  }
  const endpoints: [number, number][] = [];
  for (let e = 0; e < graph.edges.length; e++) {
    const edge = graph.edges[e];
    const from = indexOf.get(edge.from) ?? -1;
    const to = indexOf.get(edge.to) ?? -1;
    endpoints.push([from, to]);
    if (to >= 0) inputEdges[to].push(e);
    if (from >= 0 && to >= 0) {
      succ[from].push(to);
      pred[to].push(from);
      outputEdges[from].push(e);
    }
  }
  return { indexOf, succ, pred, inputEdges, outputEdges, endpoints };
}

/**
 * Strongly connected components that contain a cycle (two or more nodes, or one node with an
 * edge to itself), each as its node indices ascending; components in order of their smallest
 * index. Tarjan's algorithm, iterative so that a long chain cannot overflow the stack.
 */
export function cyclicComponents(structure: GraphStructure): number[][] {
  const { succ } = structure;
  const n = succ.length;
  const index = new Int32Array(n).fill(-1);
  const low = new Int32Array(n);
  const onStack = new Uint8Array(n);
  const stack: number[] = [];
  const out: number[][] = [];
  let counter = 0;
  // explicit DFS frames: node and the position in its successor list
  const frameNode: number[] = [];
  const frameEdge: number[] = [];
  for (let root = 0; root < n; root++) {
    if (index[root] !== -1) continue;
    frameNode.push(root);
    frameEdge.push(0);
    index[root] = low[root] = counter++;
    stack.push(root);
    onStack[root] = 1;
    while (frameNode.length > 0) {
      const top = frameNode.length - 1;
      const v = frameNode[top];
      const k = frameEdge[top];
      if (k < succ[v].length) {
        frameEdge[top] = k + 1;
        const w = succ[v][k];
        if (index[w] === -1) {
          index[w] = low[w] = counter++;
          stack.push(w);
          onStack[w] = 1;
          frameNode.push(w);
          frameEdge.push(0);
        } else if (onStack[w] === 1 && index[w] < low[v]) {
          low[v] = index[w];
        }
        continue;
      }
      frameNode.pop();
      frameEdge.pop();
      if (frameNode.length > 0) {
        const parent = frameNode[frameNode.length - 1];
        if (low[v] < low[parent]) low[parent] = low[v];
      }
      if (low[v] !== index[v]) continue;
      const component: number[] = [];
      let w: number;
      do {
        w = stack.pop() as number;
        onStack[w] = 0;
        component.push(w);
      } while (w !== v);
      if (component.length > 1 || succ[v].includes(v)) out.push(component.sort((a, b) => a - b));
    }
  }
  return out.sort((a, b) => a[0] - b[0]);
}

/**
 * One simple cycle inside a cyclic component, as node indices in edge order (the last leads
 * back to the first). Walks from the component's smallest node along edges that stay inside
 * it until a node repeats; inside a strongly connected component such a walk never stalls.
 */
export function cycleInComponent(structure: GraphStructure, component: readonly number[]): number[] {
  const inside = new Set(component);
  const seenAt = new Map<number, number>();
  const walk: number[] = [];
  let v = component[0];
  while (!seenAt.has(v)) {
    seenAt.set(v, walk.length);
    walk.push(v);
    let next = -1;
    for (const w of structure.succ[v]) {
      if (inside.has(w)) {
        next = w;
        break;
      }
    }
    if (next < 0) return walk; // unreachable for a true component; keeps the walk finite
    v = next;
  }
  return walk.slice(seenAt.get(v));
}

/** Per node: 1 when it reaches `target` along resolved edges (the target reaches itself). */
export function reachesNode(structure: GraphStructure, target: number): Uint8Array {
  const n = structure.pred.length;
  const reach = new Uint8Array(n);
  if (target < 0 || target >= n) return reach;
  const queue = [target];
  reach[target] = 1;
  for (let head = 0; head < queue.length; head++) {
    for (const p of structure.pred[queue[head]]) {
      if (reach[p] === 0) {
        reach[p] = 1;
        queue.push(p);
      }
    }
  }
  return reach;
}

/**
 * A topological order of the indexed nodes (every node after the nodes it reads from), or
 * null when the graph has a cycle. Kahn's algorithm; ties go to the smaller node index, so
 * the order is deterministic and follows the document where it can. Duplicate-id nodes
 * (not indexed) are left out.
 */
export function topologicalOrder(structure: GraphStructure): number[] | null {
  const n = structure.succ.length;
  const indexed = new Uint8Array(n);
  for (const i of structure.indexOf.values()) indexed[i] = 1;
  const indegree = new Int32Array(n);
  for (let v = 0; v < n; v++) for (const w of structure.succ[v]) indegree[w]++;
  // a small binary heap of ready indices keeps the order deterministic
  const heap: number[] = [];
  const push = (x: number): void => {
    heap.push(x);
    let i = heap.length - 1;
    while (i > 0) {
      const p = (i - 1) >> 1;
      if (heap[p] <= heap[i]) break;
      [heap[p], heap[i]] = [heap[i], heap[p]];
      i = p;
    }
  };
  const pop = (): number => {
    const top = heap[0];
    const last = heap.pop() as number;
    if (heap.length > 0) {
      heap[0] = last;
      let i = 0;
      for (;;) {
        const l = 2 * i + 1;
        const r = l + 1;
        let m = i;
        if (l < heap.length && heap[l] < heap[m]) m = l;
        if (r < heap.length && heap[r] < heap[m]) m = r;
        if (m === i) break;
        [heap[m], heap[i]] = [heap[i], heap[m]];
        i = m;
      }
    }
    return top;
  };
  let nIndexed = 0;
  for (let v = 0; v < n; v++) {
    if (indexed[v] === 0) continue;
    nIndexed++;
    if (indegree[v] === 0) push(v);
  }
  const order: number[] = [];
  while (heap.length > 0) {
    const v = pop();
    order.push(v);
    for (const w of structure.succ[v]) if (--indegree[w] === 0) push(w);
  }
  return order.length === nIndexed ? order : null;
}
