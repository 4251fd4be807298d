/**
 * `<BehaviorEditor document registry diagnostics statuses? onChange onSelect />`: the
 * behavior tree and event editor (after Groot2). The canvas is derived from the document
 * (`treeToFlow` / `eventToFlow`, laid out top-down), never the other way round; every edit
 * leaves as change objects through `onChange(changes, label, target)`, relative to the tree
 * document (`target` 'tree') or the event document ('event'), for the caller to prefix and
 * apply. Edits: a palette entry clicked (added under the selected node) or dropped onto a
 * node; a node dragged onto another (reparent) or sideways (move among siblings); a
 * connection drawn from a parent's lower handle to a node's upper one (reparent); the
 * node's move and delete buttons, or Delete; the inspector's fields. Refusals show as a
 * notice and go to `onRefused`. With `statuses` (see `statusAt`) each node shows its
 * status and the running path is highlighted; `actors` lists each character's state.
 * Props in, callbacks out: no global store. Remount it (a React `key`) to show another
 * document with a fresh view.
 */
import {
  applyNodeChanges, Background, Controls, Panel, ReactFlow, ReactFlowProvider, useReactFlow,
  type Connection, type Edge, type NodeChange, type OnNodeDrag,
} from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { useCallback, useMemo, useState, type DragEvent, type KeyboardEvent, type ReactElement } from 'react';
import type { NodeTypeRegistry } from '../../behavior/tree/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { ActorStates } from './actor-states.tsx';
import { BehaviorPalette } from './behavior-palette.tsx';
import { behaviorNodeTypes } from './behavior-nodes.tsx';
import type { DocChange } from './doc-change.ts';
import { EventInspector, TreeInspector } from './document-inspector.tsx';
import { decideNodeDrop, nodeUnderPoint, paletteDropIndex, type FlowBox } from './drop-target.ts';
import { BehaviorEditorContext, type BehaviorEditorActions } from './editor-context.ts';
import { withStatuses } from './flow-status.ts';
import type { BehaviorFlow, BehaviorFlowEdge, BehaviorFlowNode } from './flow-types.ts';
import { NodeInspector } from './node-inspector.tsx';
import { PALETTE_DRAG_TYPE } from './palette.ts';
import type { ActorMonitorState, NodeStatusMap } from './status-log.ts';
import type { EditRefused, EventDocument, TreeDocument } from './tree-document.ts';
import { addChild, moveChild, removeSubtree, reparent, reparentRefusal, shiftAmongSiblings, type EditResult } from './tree-edits.ts';
import { eventToFlow, NODE_WIDTH, treeToFlow } from './tree-to-flow.ts';
import { nodeAt, nodeDocPath, parseNodeKey } from './tree-paths.ts';
import './behavior-editor.css';

/** What the editor shows: a tree, or an event with its tree (undefined when the scene lacks it). */
export type BehaviorEditorDocument =
  | { readonly kind: 'tree'; readonly tree: TreeDocument }
  | { readonly kind: 'event'; readonly event: EventDocument; readonly tree?: TreeDocument };

/** Which document a change list is relative to. */
export type EditTarget = 'tree' | 'event';

/** The selection the editor reports. */
export type BehaviorSelection =
  | { readonly kind: 'node'; readonly key: string; readonly path: number[]; readonly docPath: (string | number)[] }
  | { readonly kind: 'header' };

export interface BehaviorEditorProps {
  readonly document: BehaviorEditorDocument;
  readonly registry: NodeTypeRegistry;
  /** The tree's diagnostics, paths relative to the tree document (`diagnosticsUnder(all, ['trees', i])`). */
  readonly diagnostics?: readonly Diagnostic[];
  /** The event's diagnostics, paths relative to the event document. */
  readonly eventDiagnostics?: readonly Diagnostic[];
  /** Node statuses of the instance being monitored (`statusAt(log, time)[instance]`). */
  readonly statuses?: NodeStatusMap;
  /** Each character's state at the monitored time (`actorsAt(log, time)`). */
  readonly actors?: readonly ActorMonitorState[];
  readonly readOnly?: boolean;
  /** Show the palette beside the canvas. Default true. */
  readonly showPalette?: boolean;
  readonly onChange: (changes: DocChange[], label: string, target: EditTarget) => void;
  readonly onSelect?: (selection: BehaviorSelection | null) => void;
  readonly onRefused?: (refusal: EditRefused) => void;
  /** Clicking a character's row in the monitor picks its tree instance. */
  readonly onPickInstance?: (instance: string) => void;
}

const NO_DIAGNOSTICS: readonly Diagnostic[] = [];

/** The behavior tree and event editor. */
export function BehaviorEditor(props: BehaviorEditorProps): ReactElement {
  const { document: doc, registry } = props;
  const diagnostics = props.diagnostics ?? NO_DIAGNOSTICS;
  const eventDiagnostics = props.eventDiagnostics ?? NO_DIAGNOSTICS;
  const flow = useMemo<BehaviorFlow>(() => (doc.kind === 'tree'
    ? treeToFlow(doc.tree, registry, diagnostics)
    : eventToFlow(doc.event, doc.tree, registry, { event: eventDiagnostics, tree: diagnostics })), [doc, registry, diagnostics, eventDiagnostics]);
  const shown = useMemo(() => (props.statuses === undefined ? flow : withStatuses(flow, props.statuses)), [flow, props.statuses]);
  // the provider's initial nodes only seed its store (and a server render); the canvas stays controlled
  return (
    <ReactFlowProvider initialNodes={shown.nodes} initialEdges={shown.edges}>
      <EditorBody {...props} shown={shown} />
    </ReactFlowProvider>
  );
}

function toBox(n: BehaviorFlowNode): FlowBox {
  return { id: n.id, x: n.position.x, y: n.position.y, width: n.measured?.width ?? NODE_WIDTH, height: n.measured?.height ?? 60 };
}

/** The new canvas nodes with the sizes React Flow measured for the old ones (it would hide unmeasured nodes). */
function carryMeasured(next: readonly BehaviorFlowNode[], prev: readonly BehaviorFlowNode[], selected: string | null): BehaviorFlowNode[] {
  const old = new Map(prev.map((n) => [n.id, n]));
  return next.map((n) => ({ ...n, selected: n.id === selected, ...(old.get(n.id)?.measured !== undefined ? { measured: old.get(n.id)?.measured } : {}) }) as BehaviorFlowNode);
}

function isTyping(e: KeyboardEvent): boolean {
  const t = e.target as { tagName?: string };
  return t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA';
}

function EditorBody(props: BehaviorEditorProps & { readonly shown: BehaviorFlow }): ReactElement {
  const { document: doc, registry, shown, actors, readOnly = false, showPalette = true, onChange, onSelect, onRefused, onPickInstance } = props;
  const tree = doc.tree;
  const rf = useReactFlow<BehaviorFlowNode, BehaviorFlowEdge>();

  const [selectedKey, setSelectedKey] = useState<string | null>(null);
  const [notice, setNotice] = useState<string | null>(null);
  const [nodes, setNodes] = useState<BehaviorFlowNode[]>(() => shown.nodes);
  const [synced, setSynced] = useState(shown);
  if (synced !== shown) {
    // the document or the statuses changed: take the new canvas, keeping the measured sizes
    setSynced(shown);
    setNodes((prev) => carryMeasured(shown.nodes, prev, selectedKey));
  }
  const selectedPath = selectedKey === null ? null : parseNodeKey(selectedKey);
  const selectedNode = tree !== undefined && selectedPath !== null ? nodeAt(tree, selectedPath) : undefined;

  const select = useCallback((key: string | null): void => {
    setSelectedKey(key);
    setNodes((prev) => prev.map((n) => (n.selected === (n.id === key) ? n : { ...n, selected: n.id === key })));
    const path = key === null ? null : parseNodeKey(key);
    if (key === null) onSelect?.(null);
    else if (path === null) onSelect?.({ kind: 'header' });
    else onSelect?.({ kind: 'node', key, path, docPath: nodeDocPath(path) });
  }, [onSelect]);

  const commit = useCallback((result: EditResult, target: EditTarget): string | null => {
    if (!result.ok) {
      setNotice(result.reason);
      onRefused?.(result);
      return result.reason;
    }
    setNotice(null);
    onChange(result.changes, result.label, target);
    if (result.select !== undefined) select(result.select.length === 0 ? 'root' : `root/${result.select.join('/')}`);
    return null;
  }, [onChange, onRefused, select]);

  const editTree = useCallback((make: (t: TreeDocument) => EditResult): string | null => {
    if (tree === undefined || readOnly) return 'nothing to edit';
    return commit(make(tree), 'tree');
  }, [tree, readOnly, commit]);

  const actions = useMemo<BehaviorEditorActions>(() => ({
    readOnly,
    select,
    shift: (key, delta) => { const p = parseNodeKey(key); if (p !== null) editTree((t) => shiftAmongSiblings(t, p, delta)); },
    remove: (key) => { const p = parseNodeKey(key); if (p !== null) editTree((t) => removeSubtree(t, p)); },
  }), [readOnly, select, editTree]);

  const onNodesChange = useCallback((changes: NodeChange<BehaviorFlowNode>[]): void => {
    setNodes((prev) => applyNodeChanges(changes.filter((c) => c.type === 'dimensions' || c.type === 'position'), prev));
  }, []);

  const onNodeDragStop: OnNodeDrag<BehaviorFlowNode> = useCallback((_e, node) => {
    const home = shown.nodes.find((n) => n.id === node.id)?.position;
    setNodes((prev) => prev.map((n) => (n.id === node.id && home !== undefined ? { ...n, position: home } : n)));
    if (node.type !== 'behaviorNode') return;
    const drop = decideNodeDrop(node.id, toBox(node), rf.getNodes().map(toBox));
    if (drop.kind === 'reparent') editTree((t) => reparent(t, registry, drop.path, drop.parent, drop.index));
    else if (drop.kind === 'move') editTree((t) => moveChild(t, drop.parent, drop.from, drop.to));
  }, [shown, rf, registry, editTree]);

  const isValidConnection = useCallback((c: Connection | Edge): boolean => {
    const child = parseNodeKey(c.target), parent = parseNodeKey(c.source);
    return tree !== undefined && child !== null && parent !== null && reparentRefusal(tree, registry, child, parent) === null;
  }, [tree, registry]);
  const onConnect = useCallback((c: Connection): void => {
    const child = parseNodeKey(c.target), parent = parseNodeKey(c.source);
    if (child !== null && parent !== null) editTree((t) => reparent(t, registry, child, parent));
  }, [registry, editTree]);

  const pick = useCallback((type: string): void => {
    const parent = selectedPath !== null && selectedNode !== undefined ? selectedPath : [];
    editTree((t) => addChild(t, registry, parent, type));
  }, [selectedPath, selectedNode, registry, editTree]);

  const onDragOver = (e: DragEvent): void => {
    if (!readOnly && e.dataTransfer.types.includes(PALETTE_DRAG_TYPE)) {
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
    }
  };
  const onDrop = (e: DragEvent): void => {
    const type = e.dataTransfer.getData(PALETTE_DRAG_TYPE);
    if (type === '') return;
    e.preventDefault();
    const at = rf.screenToFlowPosition({ x: e.clientX, y: e.clientY });
    const boxes = rf.getNodes().map(toBox);
    const target = nodeUnderPoint(boxes, at.x, at.y);
    if (target === null) {
      setNotice('Drop a node type onto the node that should take it as a child');
      return;
    }
    editTree((t) => addChild(t, registry, parseNodeKey(target) as number[], type, paletteDropIndex(boxes, target, at.x)));
  };
  const onKeyDown = (e: KeyboardEvent): void => {
    if ((e.key === 'Delete' || e.key === 'Backspace') && !isTyping(e) && selectedPath !== null && selectedPath.length > 0) {
      e.preventDefault();
      editTree((t) => removeSubtree(t, selectedPath));
    }
  };

  const flowNode = shown.nodes.find((n) => n.id === selectedKey);
  const selectedDiagnostics = flowNode?.type === 'behaviorNode' ? flowNode.data.diagnostics : [];
  const editEvent = (r: EditResult): string | null => (readOnly ? 'read only' : commit(r, 'event'));
  const editTreeWith = (r: EditResult): string | null => (readOnly ? 'read only' : commit(r, 'tree'));

  return (
    <BehaviorEditorContext.Provider value={actions}>
      <div className={`bt-editor${showPalette ? '' : ' bt-editor-no-palette'}`} data-testid="bt-editor" onKeyDown={onKeyDown}>
        {showPalette && <BehaviorPalette registry={registry} onPick={pick} disabled={readOnly || tree === undefined} />}
        <div className="bt-canvas" data-testid="bt-canvas" onDragOver={onDragOver} onDrop={onDrop}>
          <ReactFlow<BehaviorFlowNode, BehaviorFlowEdge>
            nodes={nodes} edges={shown.edges} nodeTypes={behaviorNodeTypes} onNodesChange={onNodesChange}
            onNodeDragStop={onNodeDragStop} onNodeClick={(_e, n) => select(n.id)} onPaneClick={() => select(null)}
            onConnect={onConnect} isValidConnection={isValidConnection}
            nodesDraggable={!readOnly} nodesConnectable={!readOnly} edgesFocusable={false} deleteKeyCode={null}
            defaultEdgeOptions={{ type: 'smoothstep' }} fitView minZoom={0.1}
          >
            <Background />
            <Controls showInteractive={false} />
            {actors !== undefined && (
              <Panel position="top-right"><ActorStates actors={actors} onPickInstance={onPickInstance} /></Panel>
            )}
          </ReactFlow>
          {notice !== null && (
            <div className="bt-notice" data-testid="bt-refusal" role="status">
              {notice}
              <button type="button" data-testid="bt-refusal-dismiss" onClick={() => setNotice(null)}>✕</button>
            </div>
          )}
        </div>
        <aside className="bt-side" data-testid="bt-side">
          {tree !== undefined && selectedPath !== null && selectedNode !== undefined
            ? <NodeInspector tree={tree} registry={registry} path={selectedPath} diagnostics={selectedDiagnostics} readOnly={readOnly} onEdit={editTreeWith} />
            : (
              <>
                {doc.kind === 'event' && <EventInspector event={doc.event} tree={doc.tree} readOnly={readOnly} onEdit={editEvent} />}
                {tree !== undefined && <TreeInspector tree={tree} readOnly={readOnly} onEdit={editTreeWith} />}
              </>
            )}
        </aside>
      </div>
    </BehaviorEditorContext.Provider>
  );
}
