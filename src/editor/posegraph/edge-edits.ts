/**
 * Edge edits as change objects: connect two nodes (checked by the connection rules first),
 * and set or clear an edge's weight expression (checked against the graph's parameters).
 * Disconnecting is deleting edges (node-edits.ts).
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { PoseGraphDef, PoseGraphEdge } from '../../core/posegraph/index.ts';
import { checkConnection, type ConnectionEnds } from './connection-rules.ts';
import { applyGraphChanges, type GraphChange } from './graph-change.ts';
import { layoutChanges } from './layout-edits.ts';
import type { EditResult } from './node-edits.ts';
import { checkWeightText } from './weight-text.ts';

/**
 * Connects `source` to `target` with a new edge at the end of `edges` (no weight: weight 1
 * into a blend; a blend takes it as its last input). Refused with the rule's reason when
 * the connection rules refuse it.
 */
export function connectTransaction(graph: PoseGraphDef, registry: PoseNodeRegistry, connection: ConnectionEnds): EditResult {
  const check = checkConnection(graph, registry, connection);
  if (!check.ok) return { ok: false, reason: check.reason };
  const edge: PoseGraphEdge = { from: connection.source, to: connection.target };
  const insert: GraphChange = { op: 'insert', path: ['edges', graph.edges.length], value: edge };
  const after = applyGraphChanges(graph, [insert]);
  return { ok: true, transaction: { label: `Connect ${edge.from} to ${edge.to}`, changes: [insert, ...layoutChanges(graph, after)] } };
}

/**
 * Sets the weight of edge `index` to the typed `text` (empty: no weight), after checking it
 * parses and names only the graph's parameters; refused with the reason otherwise.
 */
export function weightTransaction(graph: PoseGraphDef, index: number, text: string): EditResult {
  const edge = graph.edges[index];
  if (edge === undefined) return { ok: false, reason: `there is no edge ${index}` };
  const check = checkWeightText(text, graph.params ?? {});
  if (!check.ok) return { ok: false, reason: check.error };
  if (check.weight === edge.weight) return { ok: false, reason: 'the weight is unchanged' };
  const label = `Weight of ${edge.from} -> ${edge.to}`;
  if (check.weight !== undefined) {
    return { ok: true, transaction: { label, changes: [{ op: 'set', path: ['edges', index, 'weight'], value: check.weight, previous: edge.weight }] } };
  }
  const { weight: _weight, ...rest } = edge;
  return { ok: true, transaction: { label, changes: [{ op: 'set', path: ['edges', index], value: rest, previous: edge }] } };
}
