/**
 * Flow -> model for edits: what React Flow reports (node and edge changes, a new
 * connection, a deletion) turned into change objects on the graph. Only what the document
 * holds becomes a change: a drag that ends moves nodes (layout only), a connection adds an
 * edge, a deletion removes nodes and edges; selection, measuring and drags in progress are
 * view state and give nothing.
 */
import type { Connection, EdgeChange, NodeChange } from '@xyflow/react';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { checkConnection, refusalDiagnostic } from './connection-rules.ts';
import { connectTransaction } from './edge-edits.ts';
import type { XY } from './editor-layout.ts';
import { edgeIndexByFlowId, nodeIndexByFlowId } from './flow-ids.ts';
import type { PoseFlowEdge, PoseFlowNode } from './flow-types.ts';
import { applyGraphChanges, type GraphTransaction } from './graph-change.ts';
import { moveTransaction } from './layout-edits.ts';
import { deleteTransaction } from './node-edits.ts';

/** Something the user did in React Flow. */
export type FlowEdit =
  | { readonly kind: 'nodes'; readonly changes: readonly NodeChange<PoseFlowNode>[] }
  | { readonly kind: 'edges'; readonly changes: readonly EdgeChange<PoseFlowEdge>[] }
  | { readonly kind: 'connect'; readonly connection: Connection }
  | { readonly kind: 'delete'; readonly nodes: readonly { readonly id: string }[]; readonly edges: readonly { readonly id: string }[] };

/** What an edit comes to: nothing for the document, a transaction (and the graph after it), or a refusal. */
export type FlowEditResult =
  | { readonly kind: 'none' }
  | { readonly kind: 'edit'; readonly transaction: GraphTransaction; readonly graph: PoseGraphDef }
  | { readonly kind: 'refused'; readonly reason: string; readonly diagnostic: Diagnostic };

const NONE: FlowEditResult = { kind: 'none' };

function edited(graph: PoseGraphDef, transaction: GraphTransaction): FlowEditResult {
  if (transaction.changes.length === 0) return NONE;
  return { kind: 'edit', transaction, graph: applyGraphChanges(graph, transaction.changes) };
}

function graphNodeIds(graph: PoseGraphDef, flowIds: Iterable<string>): string[] {
  const byFlowId = nodeIndexByFlowId(graph);
  const out: string[] = [];
  for (const id of flowIds) {
    const i = byFlowId.get(id);
    if (i !== undefined) out.push(graph.nodes[i].id);
  }
  return out;
}

function graphEdgeIndices(graph: PoseGraphDef, flowIds: Iterable<string>): number[] {
  const byFlowId = edgeIndexByFlowId(graph);
  const out: number[] = [];
  for (const id of flowIds) {
    const i = byFlowId.get(id);
    if (i !== undefined) out.push(i);
  }
  return out;
}

function nodeChanges(graph: PoseGraphDef, changes: readonly NodeChange<PoseFlowNode>[]): FlowEditResult {
  const removed = changes.flatMap((c) => (c.type === 'remove' ? [c.id] : []));
  if (removed.length > 0) return edited(graph, deleteTransaction(graph, graphNodeIds(graph, removed)));
  const byFlowId = nodeIndexByFlowId(graph);
  const moves = new Map<string, XY>();
  for (const c of changes) {
    // a drag in progress (dragging: true) is view state; its end (false) or a set position is an edit
    if (c.type !== 'position' || c.position === undefined || c.dragging === true) continue;
    const i = byFlowId.get(c.id);
    if (i !== undefined) moves.set(graph.nodes[i].id, c.position);
  }
  return moves.size === 0 ? NONE : edited(graph, moveTransaction(graph, moves));
}

/**
 * Turns one React Flow edit into a transaction on `graph` (or nothing, or a refusal with
 * its `editor/connection-refused` notice). Pure: `graph` is not changed.
 */
export function fromFlowEdit(graph: PoseGraphDef, registry: PoseNodeRegistry, edit: FlowEdit): FlowEditResult {
  switch (edit.kind) {
    case 'nodes':
      return nodeChanges(graph, edit.changes);
    case 'edges': {
      const removed = edit.changes.flatMap((c) => (c.type === 'remove' ? [c.id] : []));
      return removed.length === 0 ? NONE : edited(graph, deleteTransaction(graph, [], graphEdgeIndices(graph, removed)));
    }
    case 'connect': {
      const check = checkConnection(graph, registry, edit.connection);
      if (!check.ok) return { kind: 'refused', reason: check.reason, diagnostic: refusalDiagnostic(edit.connection, check) };
      const result = connectTransaction(graph, registry, edit.connection);
      return result.ok ? edited(graph, result.transaction) : NONE;
    }
    case 'delete':
      return edited(graph, deleteTransaction(graph, graphNodeIds(graph, edit.nodes.map((n) => n.id)), graphEdgeIndices(graph, edit.edges.map((e) => e.id))));
  }
}
