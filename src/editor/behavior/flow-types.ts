/**
 * The React Flow shapes of the behavior editor. Node data is JSON only (ids, the node's own
 * definition, derived labels), never callbacks: the canvas is derived from the document, and
 * `flowToTree` rebuilds the document from it. Node ids are node keys (`'root/2/0'`), the
 * same strings the status log uses; the header (a tree's parameters, or an event's roles)
 * has the id `HEADER_ID`. Types only: the pure modules never load React.
 */
import type { Edge, Node } from '@xyflow/react';
import type { TreeNodeDef } from '../../behavior/tree/index.ts';
import type { ArgRow, RoleRow } from './event-roles.ts';
import type { NodeDiagnostic } from './node-diagnostics.ts';
import type { NodeSummary } from './node-summary.ts';
import type { EventDocument, TreeMeta } from './tree-document.ts';

/** The id of the header node. */
export const HEADER_ID = 'header';

/** How the monitor shows a node: the log's statuses, with `halted` shown as idle. */
export type DisplayStatus = 'idle' | 'running' | 'success' | 'failure' | 'halting';

/** A tree node's data. */
export interface TreeNodeData {
  [key: string]: unknown;
  readonly key: string;
  readonly path: readonly number[];
  /** The node's own definition without its children (a copy). */
  readonly def: Omit<TreeNodeDef, 'children'>;
  /** Whether the document writes a `children` list (possibly empty). */
  readonly hasChildrenList: boolean;
  readonly childCount: number;
  readonly summary: NodeSummary;
  /** Whether the node can take one more child (a composite, or an empty decorator). */
  readonly acceptsChild: boolean;
  readonly isFirstChild: boolean;
  readonly isLastChild: boolean;
  readonly diagnostics: readonly NodeDiagnostic[];
  /** Set by `withStatuses`. */
  readonly status?: DisplayStatus;
  readonly onRunningPath?: boolean;
}

/** One parameter row of a tree header. */
export interface ParamRow {
  readonly name: string;
  readonly type: string;
  /** The default as short text, '' when none. */
  readonly defaultText: string;
  readonly description?: string;
}

/** The header of a tree view: the tree's id, description and parameters. */
export interface TreeHeaderData {
  [key: string]: unknown;
  readonly meta: TreeMeta;
  readonly params: readonly ParamRow[];
  readonly diagnostics: readonly NodeDiagnostic[];
}

/** The header of an event view: the event, its roles and arguments above its tree. */
export interface EventHeaderData {
  [key: string]: unknown;
  /** The event definition (a copy). */
  readonly event: EventDocument;
  /** The event's tree without its root, or null when the scene lacks it. */
  readonly treeMeta: TreeMeta | null;
  readonly roles: readonly RoleRow[];
  readonly args: readonly ArgRow[];
  readonly diagnostics: readonly NodeDiagnostic[];
}

export type TreeFlowNode = Node<TreeNodeData, 'behaviorNode'>;
export type TreeHeaderNode = Node<TreeHeaderData, 'treeHeader'>;
export type EventHeaderNode = Node<EventHeaderData, 'eventHeader'>;
export type BehaviorFlowNode = TreeFlowNode | TreeHeaderNode | EventHeaderNode;

/** An edge from a parent (or the header) to a child; `index` is the child's place. */
export type BehaviorFlowEdge = Edge<{ index: number }>;

/** The canvas of one tree or event. */
export interface BehaviorFlow {
  readonly nodes: BehaviorFlowNode[];
  readonly edges: BehaviorFlowEdge[];
}
