/**
 * The React Flow nodes and edges the pose graph editor draws. Their `data` is plain JSON
 * derived from the graph (the graph node or edge itself, its handles, its diagnostics'
 * messages), never callbacks: the graph is the source of truth and a flow is a view of it.
 */
import type { Edge, Node } from '@xyflow/react';
import type { Severity } from '../../core/diagnostics/index.ts';
import type { PoseGraphEdge, PoseGraphNode } from '../../core/posegraph/index.ts';
import type { HandleSpec, NodeRole } from './node-ports.ts';

/**
 * The React Flow node types, one per graph node type, prefixed: React Flow's stylesheet
 * styles its built-in `input`, `output` and `default` types, which a bare `output` would hit.
 */
export type PoseFlowNodeType = `pose-${PoseGraphNode['type']}`;

/** The React Flow node type of a graph node type. */
export function flowNodeType(type: PoseGraphNode['type']): PoseFlowNodeType {
  return `pose-${type}`;
}

/** What a drawn node shows. */
export type PoseFlowNodeData = {
  /** The graph node, as in the document. */
  readonly def: PoseGraphNode;
  /** Its index in the graph's `nodes`. */
  readonly index: number;
  readonly role: NodeRole;
  /** The node kind and type name, e.g. "generator · locomotion". */
  readonly subtitle: string;
  readonly inputs: readonly HandleSpec[];
  readonly outputs: readonly HandleSpec[];
  /** Where its position came from: its layout entry, or the automatic layout. */
  readonly placed: 'layout' | 'auto';
  readonly muted: boolean;
  readonly solo: boolean;
  /** The worst severity among its diagnostics, null when it has none. */
  readonly severity: Severity | null;
  readonly messages: readonly string[];
};

/** What a drawn edge shows. */
export type PoseFlowEdgeData = {
  /** The graph edge, as in the document. */
  readonly def: PoseGraphEdge;
  /** Its index in the graph's `edges`. */
  readonly index: number;
  /** The weight expression's text ("" when it has none). */
  readonly weightText: string;
  /** True when it enters a blend (only there does a weight count). */
  readonly intoBlend: boolean;
  /** What flows along it. */
  readonly flow: 'pose' | 'shadow';
  readonly severity: Severity | null;
  readonly messages: readonly string[];
};

/** A drawn pose graph node. */
export type PoseFlowNode = Node<PoseFlowNodeData, PoseFlowNodeType>;
/** A drawn pose graph edge (custom edge type `weighted`). */
export type PoseFlowEdge = Edge<PoseFlowEdgeData, 'weighted'>;
