/**
 * Connection rules while an edge is drawn: a connection that would make the graph invalid
 * is refused before the edge exists, with a reason the editor shows as an
 * `editor/connection-refused` notice. The rules follow validation (validate.ts): no
 * self-loop, no cycle, no edge out of the output, no input into a generator, at most one
 * input into a transformer, filter, probe or the output, and no second edge between the
 * same two nodes.
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { nodeRole } from './node-ports.ts';

/** The ends of a connection being drawn (React Flow's `Connection` fits). */
export interface ConnectionEnds {
  readonly source: string;
  readonly target: string;
  readonly sourceHandle?: string | null;
  readonly targetHandle?: string | null;
}

/** Which rule refused a connection. */
export type ConnectionRule =
  | 'self-loop' | 'unknown-node' | 'output-source' | 'generator-input' | 'second-input' | 'duplicate-edge' | 'cycle';

/** The verdict on a connection. */
export type ConnectionCheck =
  | { readonly ok: true }
  | { readonly ok: false; readonly rule: ConnectionRule; readonly reason: string };

const q = (s: string): string => JSON.stringify(s);

/** True when `from` reaches `to` along the graph's edges (BFS over node ids). */
function reaches(graph: PoseGraphDef, from: string, to: string): boolean {
  const succ = new Map<string, string[]>();
  for (const e of graph.edges) {
    const list = succ.get(e.from);
    if (list === undefined) succ.set(e.from, [e.to]);
    else list.push(e.to);
  }
  const seen = new Set([from]);
  const queue = [from];
  for (let head = 0; head < queue.length; head++) {
    const v = queue[head];
    if (v === to) return true;
    for (const w of succ.get(v) ?? []) {
      if (seen.has(w)) continue;
      seen.add(w);
      queue.push(w);
    }
  }
  return false;
}

function refuse(rule: ConnectionRule, reason: string): ConnectionCheck {
  return { ok: false, rule, reason };
}

/**
 * Checks the connection `source -> target` against `graph` as it is now. Refuses, in this
 * order: a self-loop; an end that names no node; a source that is the output; a duplicate
 * of an existing edge; a target that is a generator; a second input into a node that takes
 * one (transformer, filter, probe, output, or a choreographer of an unknown type); a cycle
 * (the target already reaches the source). Blends take any number of inputs.
 */
export function checkConnection(graph: PoseGraphDef, registry: PoseNodeRegistry, connection: ConnectionEnds): ConnectionCheck {
  const { source, target } = connection;
  if (source === target) return refuse('self-loop', `${q(source)} cannot feed itself`);
  const from = graph.nodes.find((n) => n.id === source);
  const to = graph.nodes.find((n) => n.id === target);
  if (from === undefined) return refuse('unknown-node', `there is no node ${q(source)}`);
  if (to === undefined) return refuse('unknown-node', `there is no node ${q(target)}`);
  if (from.type === 'output') return refuse('output-source', `the output ${q(source)} feeds no other node`);
  if (graph.edges.some((e) => e.from === source && e.to === target)) {
    return refuse('duplicate-edge', `${q(source)} is connected to ${q(target)} already`);
  }
  const role = nodeRole(to, registry);
  if (role === 'generator') return refuse('generator-input', `${q(target)} is a generator and takes no input`);
  if (role !== 'blend') {
    const existing = graph.edges.find((e) => e.to === target);
    if (existing !== undefined) {
      const what = role === 'unknown-choreographer' ? 'choreographer' : role;
      return refuse('second-input', `${what} ${q(target)} takes one input and has one already (from ${q(existing.from)})`);
    }
  }
  if (reaches(graph, target, source)) return refuse('cycle', `${q(target)} already feeds ${q(source)}: the edge would make a cycle`);
  return { ok: true };
}

/** The notice for a refused connection: `editor/connection-refused` with the reason. */
export function refusalDiagnostic(connection: ConnectionEnds, check: ConnectionCheck & { ok: false }): Diagnostic {
  return diagnostic('editor/connection-refused', ['edges'],
    `cannot connect ${q(connection.source)} to ${q(connection.target)}: ${check.reason}`);
}
