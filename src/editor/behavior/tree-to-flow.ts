/**
 * Model to canvas and back. `treeToFlow` turns a tree document into React Flow nodes and
 * edges laid out top-down (a header with the tree's parameters, the root below it, children
 * left to right in document order), each node labelled with its type and key arguments and
 * carrying the diagnostics that concern it. `eventToFlow` does the same for an event: a
 * header with one row per role (and the event's argument values) above its tree.
 * `flowToTree` / `flowToEvent` rebuild the documents from the canvas data alone, so
 * document -> flow -> document is the identity.
 */
import type { NodeTypeRegistry, TreeNodeDef } from '../../behavior/tree/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { cloneJson } from './doc-change.ts';
import { eventArgRows, eventRoles } from './event-roles.ts';
import {
  HEADER_ID, type BehaviorFlow, type BehaviorFlowEdge, type BehaviorFlowNode, type EventHeaderNode, type ParamRow,
  type TreeFlowNode, type TreeHeaderNode,
} from './flow-types.ts';
import { placeTreeDiagnostics, type NodeDiagnostic } from './node-diagnostics.ts';
import { formatArg, summarizeNode } from './node-summary.ts';
import { treeParams, type EventDocument, type TreeDocument, type TreeMeta } from './tree-document.ts';
import { layoutTree, type LayoutItem, type TreeLayoutOptions } from './tree-layout.ts';
import { nodeKey, walkTree } from './tree-paths.ts';

/** Box sizes in flow units: what the CSS of the node components draws. */
export const NODE_WIDTH = 200;
export const HEADER_WIDTH = 260;
export const ROW_HEIGHT = 18;
const NODE_BASE_HEIGHT = 46;
const HEADER_BASE_HEIGHT = 40;

/** Options of the flow builders. */
export interface FlowOptions {
  readonly layout?: Partial<TreeLayoutOptions>;
}

function nodeHeight(rows: number, diagnostics: number): number {
  return NODE_BASE_HEIGHT + ROW_HEIGHT * rows + (diagnostics > 0 ? ROW_HEIGHT : 0);
}

function metaOf(tree: TreeDocument): TreeMeta {
  const { root: _root, ...meta } = tree;
  return cloneJson(meta);
}

function paramRows(tree: TreeDocument): ParamRow[] {
  return Object.entries(treeParams(tree)).map(([name, p]) => ({
    name, type: p.type, defaultText: p.default !== undefined ? formatArg(p.default) : '',
    ...(p.description !== undefined ? { description: p.description } : {}),
  }));
}

interface Body {
  nodes: TreeFlowNode[];
  edges: BehaviorFlowEdge[];
  items: LayoutItem[];
  document: NodeDiagnostic[];
}

/** The tree's nodes and edges (no header), with layout items and the document-level diagnostics. */
function treeBody(tree: TreeDocument, registry: NodeTypeRegistry, diagnostics: readonly Diagnostic[]): Body {
  const keys = new Set<string>();
  walkTree(tree.root, (_n, path) => keys.add(nodeKey(path)));
  const placed = placeTreeDiagnostics(diagnostics, (k) => keys.has(k));
  const body: Body = { nodes: [], edges: [], items: [], document: placed.document };
  walkTree(tree.root, (node, path) => {
    const key = nodeKey(path);
    const spec = registry[node.type];
    const summary = summarizeNode(node, registry);
    const childCount = node.children?.length ?? 0;
    const diags = placed.byNode[key] ?? [];
    const parent = path.length === 0 ? null : nodeKey(path.slice(0, -1));
    const index = path.length === 0 ? 0 : path[path.length - 1];
    const siblings = path.length === 0 ? 1 : siblingCount(tree.root, path);
    const { children: _children, ...def } = node;
    body.nodes.push({
      id: key, type: 'behaviorNode', position: { x: 0, y: 0 },
      data: {
        key, path: [...path], def: cloneJson(def), hasChildrenList: node.children !== undefined, childCount, summary,
        acceptsChild: spec !== undefined && (spec.category === 'composite' || (spec.category === 'decorator' && childCount === 0)),
        isFirstChild: index === 0, isLastChild: index === siblings - 1, diagnostics: diags,
      },
    });
    body.items.push({ id: key, width: NODE_WIDTH, height: nodeHeight(summary.rows.length, diags.length), parent, index });
    if (parent !== null) body.edges.push({ id: `${parent}->${key}`, source: parent, target: key, data: { index } });
  });
  return body;
}

function siblingCount(root: TreeNodeDef, path: readonly number[]): number {
  let node: TreeNodeDef | undefined = root;
  for (let i = 0; i < path.length - 1 && node !== undefined; i++) node = node.children?.[path[i]];
  return node?.children?.length ?? 0;
}

/** Positions every node from the layout and hangs the header above the root. */
function assemble(header: BehaviorFlowNode, headerHeight: number, body: Body, hasRoot: boolean, opts: FlowOptions): BehaviorFlow {
  const items: LayoutItem[] = [{ id: HEADER_ID, width: HEADER_WIDTH, height: headerHeight, parent: null, index: 0 }];
  for (const it of body.items) items.push(it.parent === null ? { ...it, parent: HEADER_ID } : it);
  const at = layoutTree(items, opts.layout);
  const nodes: BehaviorFlowNode[] = [{ ...header, position: at[HEADER_ID] }];
  for (const n of body.nodes) nodes.push({ ...n, position: at[n.id] });
  const edges: BehaviorFlowEdge[] = hasRoot
    ? [{ id: `${HEADER_ID}->root`, source: HEADER_ID, target: 'root', data: { index: 0 }, deletable: false }, ...body.edges]
    : body.edges;
  return { nodes, edges };
}

/**
 * The canvas of a tree document. `diagnostics` have paths relative to the tree document
 * (see `diagnosticsUnder`); each shows on the node it concerns, the rest on the header.
 */
export function treeToFlow(tree: TreeDocument, registry: NodeTypeRegistry, diagnostics: readonly Diagnostic[] = [], opts: FlowOptions = {}): BehaviorFlow {
  const body = treeBody(tree, registry, diagnostics);
  const params = paramRows(tree);
  const header: TreeHeaderNode = {
    id: HEADER_ID, type: 'treeHeader', position: { x: 0, y: 0 }, deletable: false, draggable: false,
    data: { meta: metaOf(tree), params, diagnostics: body.document },
  };
  return assemble(header, HEADER_BASE_HEIGHT + ROW_HEIGHT * params.length + (body.document.length > 0 ? ROW_HEIGHT : 0), body, true, opts);
}

/** Diagnostics of an event view: the event's (paths relative to the event) and its tree's. */
export interface EventDiagnostics {
  readonly event?: readonly Diagnostic[];
  readonly tree?: readonly Diagnostic[];
}

/**
 * The canvas of an event: a header with the event's priority and policy, one row per role
 * and one per argument, above its tree (`tree` undefined when the scene lacks it).
 */
export function eventToFlow(event: EventDocument, tree: TreeDocument | undefined, registry: NodeTypeRegistry, diagnostics: EventDiagnostics = {}, opts: FlowOptions = {}): BehaviorFlow {
  const body: Body = tree === undefined ? { nodes: [], edges: [], items: [], document: [] } : treeBody(tree, registry, diagnostics.tree ?? []);
  const eventDiags: NodeDiagnostic[] = (diagnostics.event ?? []).map((d) => {
    const port = d.path[0] === 'args' && typeof d.path[1] === 'string' ? d.path[1] : undefined;
    return { code: d.code, severity: d.severity, message: d.message, field: [...d.path], ...(port !== undefined ? { port } : {}) };
  });
  const roles = eventRoles(event, tree);
  const args = eventArgRows(event, tree);
  const all = [...eventDiags, ...body.document];
  const header: EventHeaderNode = {
    id: HEADER_ID, type: 'eventHeader', position: { x: 0, y: 0 }, deletable: false, draggable: false,
    data: { event: cloneJson(event), treeMeta: tree === undefined ? null : metaOf(tree), roles, args, diagnostics: all },
  };
  const rows = 2 + roles.length + args.length + (all.length > 0 ? 1 : 0);
  return assemble(header, HEADER_BASE_HEIGHT + ROW_HEIGHT * rows, body, tree !== undefined, opts);
}

/** The tree rebuilt from a canvas (its header and its nodes), or null when it holds no tree. */
export function flowToTree(flow: BehaviorFlow): TreeDocument | null {
  const header = flow.nodes.find((n) => n.id === HEADER_ID);
  const meta = header?.type === 'treeHeader' ? header.data.meta : header?.type === 'eventHeader' ? header.data.treeMeta : null;
  if (meta === null || meta === undefined) return null;
  const byKey = new Map<string, TreeFlowNode>();
  for (const n of flow.nodes) if (n.type === 'behaviorNode') byKey.set(n.id, n);
  const kids = new Map<string, { index: number; target: string }[]>();
  for (const e of flow.edges) {
    if (e.source === HEADER_ID) continue;
    const list = kids.get(e.source) ?? [];
    list.push({ index: e.data?.index ?? 0, target: e.target });
    kids.set(e.source, list);
  }
  const build = (key: string): TreeNodeDef => {
    const n = byKey.get(key);
    if (n === undefined) throw new Error(`[editor/behavior] the flow has an edge to a missing node ${JSON.stringify(key)}`);
    const def = cloneJson(n.data.def) as TreeNodeDef;
    const list = (kids.get(key) ?? []).sort((a, b) => a.index - b.index);
    if (n.data.hasChildrenList || list.length > 0) def.children = list.map((c) => build(c.target));
    return def;
  };
  if (!byKey.has('root')) return null;
  return { ...cloneJson(meta), root: build('root') } as TreeDocument;
}

/** The event rebuilt from an event canvas, or null when the canvas is not an event's. */
export function flowToEvent(flow: BehaviorFlow): EventDocument | null {
  const header = flow.nodes.find((n) => n.id === HEADER_ID);
  return header?.type === 'eventHeader' ? cloneJson(header.data.event) : null;
}
