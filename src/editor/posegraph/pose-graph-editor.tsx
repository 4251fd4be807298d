/**
 * `<PoseGraphEditor>`: the React Flow editor of one character type's pose graph. Props in,
 * callbacks out: the graph (the source of truth), the registry, graph-relative diagnostics
 * and the skeleton come in; every edit goes out as change objects with an undo label
 * (`onChange`), the selection as node ids and edge indices (`onSelect`), and refused
 * connections as `editor/connection-refused` notices (`onNotice`, and a toast). The flow
 * is redrawn from the graph on every change; only view state (sizes, selection, a drag in
 * progress) lives here. Pure logic lives in the .ts modules beside this file.
 */
import '@xyflow/react/dist/style.css';
import './pose-graph-editor.css';
import {
  Background, Controls, MiniMap, ReactFlow, ReactFlowProvider, applyEdgeChanges, applyNodeChanges, useReactFlow,
  type Connection, type EdgeChange, type EdgeTypes, type IsValidConnection, type NodeChange, type NodeTypes, type OnConnectEnd,
} from '@xyflow/react';
import { useCallback, useEffect, useLayoutEffect, useMemo, useRef, useState, type DragEvent, type KeyboardEvent } from 'react';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { autoLayoutTransaction } from './auto-layout.ts';
import { copyNodes, pasteTransaction, type PoseGraphClipboard } from './clipboard.ts';
import { checkConnection, refusalDiagnostic } from './connection-rules.ts';
import { deriveTransaction } from './derive-edit.ts';
import { weightTransaction } from './edge-edits.ts';
import { PoseGraphActionsContext, type PoseGraphActions } from './editor-actions.ts';
import { nodeIndexByFlowId } from './flow-ids.ts';
import { flowSelection, mergeFlowEdges, mergeFlowNodes, sameSelection, type PoseGraphSelection } from './flow-merge.ts';
import type { PoseFlowEdge, PoseFlowNode } from './flow-types.ts';
import { fromFlowEdit, type FlowEdit } from './from-flow-edit.ts';
import { applyGraphChanges, type GraphChange, type GraphTransaction } from './graph-change.ts';
import { flagTransaction } from './layout-edits.ts';
import { addNodeTransaction, deleteTransaction, renameTransaction, type EditResult } from './node-edits.ts';
import { PALETTE_MIME, paletteItems, paletteSpecFromText, type PaletteNodeSpec } from './palette.ts';
import { PosePalette } from './palette-panel.tsx';
import { PoseNode } from './pose-node.tsx';
import { toFlow, type PoseFlowView } from './to-flow.ts';
import { WeightEdge } from './weight-edge.tsx';

/** Props of {@link PoseGraphEditor}. */
export interface PoseGraphEditorProps {
  readonly graph: PoseGraphDef;
  readonly registry: PoseNodeRegistry;
  /** Diagnostics with paths relative to the graph (see `graphRelativeDiagnostics`). */
  readonly diagnostics?: readonly Diagnostic[];
  /** The character's skeleton: tells full poses from shadows, and enables "derive graph". */
  readonly skeleton?: SkeletonDef;
  /** Every edit: change objects on the graph (paths relative to it) and an undo label. */
  readonly onChange: (changes: readonly GraphChange[], label: string) => void;
  readonly onSelect?: (selection: PoseGraphSelection) => void;
  /** Notices the user should see (a refused connection); the editor also shows a toast. */
  readonly onNotice?: (notice: Diagnostic) => void;
}

const nodeTypes: NodeTypes = {
  'pose-choreographer': PoseNode, 'pose-blend': PoseNode, 'pose-filter': PoseNode, 'pose-probe': PoseNode, 'pose-output': PoseNode,
};
const edgeTypes: EdgeTypes = { weighted: WeightEdge };
const NO_DIAGNOSTICS: readonly Diagnostic[] = [];
const NO_SELECTION: PoseGraphSelection = { nodes: [], edges: [] };

interface ViewState {
  readonly source: PoseFlowView;
  readonly nodes: PoseFlowNode[];
  readonly edges: PoseFlowEdge[];
}

/** A toast: a diagnostic's message, or a plain refusal reason. */
interface Toast {
  readonly message: string;
  readonly code?: string;
}

function isTextField(target: EventTarget): boolean {
  return target instanceof HTMLElement && (target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.isContentEditable);
}

function PoseGraphCanvas(props: PoseGraphEditorProps) {
  const { graph, registry, diagnostics = NO_DIAGNOSTICS, skeleton, onChange, onSelect, onNotice } = props;
  const { screenToFlowPosition } = useReactFlow();
  const derived = useMemo(() => toFlow(graph, registry, diagnostics, { skeleton }), [graph, registry, diagnostics, skeleton]);
  const [view, setView] = useState<ViewState>(() => ({ source: derived, nodes: derived.nodes, edges: derived.edges }));
  let current = view;
  if (view.source !== derived) {
    current = { source: derived, nodes: mergeFlowNodes(derived.nodes, view.nodes), edges: mergeFlowEdges(derived.edges, view.edges) };
    setView(current);
  }
  // the graph as the last edit left it, so two events in one tick do not both edit a stale graph
  const latest = useRef(graph);
  useLayoutEffect(() => {
    latest.current = graph;
  }, [graph]);
  const [toast, setToast] = useState<Toast | null>(null);
  const [clipboard, setClipboard] = useState<PoseGraphClipboard | null>(null);
  const pastes = useRef(0);
  const items = useMemo(() => paletteItems(registry), [registry]);

  const emit = useCallback((t: GraphTransaction): void => {
    if (t.changes.length === 0) return;
    latest.current = applyGraphChanges(latest.current, t.changes);
    onChange(t.changes, t.label);
  }, [onChange]);
  const notify = useCallback((d: Diagnostic): void => {
    setToast({ message: d.message, code: d.code });
    onNotice?.(d);
  }, [onNotice]);
  const run = useCallback((result: EditResult): string | null => {
    if (result.ok) {
      emit(result.transaction);
      return null;
    }
    return result.reason;
  }, [emit]);
  const edit = useCallback((flowEdit: FlowEdit): void => {
    const result = fromFlowEdit(latest.current, registry, flowEdit);
    if (result.kind === 'edit') emit(result.transaction);
    else if (result.kind === 'refused') notify(result.diagnostic);
  }, [registry, emit, notify]);

  const selection = useMemo(() => flowSelection(current.nodes, current.edges), [current.nodes, current.edges]);
  const reported = useRef<PoseGraphSelection>(NO_SELECTION);
  useEffect(() => {
    if (sameSelection(selection, reported.current)) return;
    reported.current = selection;
    onSelect?.(selection);
  }, [selection, onSelect]);

  // deletions arrive once, nodes and edges together, through onDelete
  const onNodesChange = useCallback((changes: NodeChange<PoseFlowNode>[]): void => {
    const kept = changes.filter((c) => c.type !== 'remove');
    setView((v) => ({ ...v, nodes: applyNodeChanges(kept, v.nodes) }));
    edit({ kind: 'nodes', changes: kept });
  }, [edit]);
  const onEdgesChange = useCallback((changes: EdgeChange<PoseFlowEdge>[]): void => {
    setView((v) => ({ ...v, edges: applyEdgeChanges(changes.filter((c) => c.type !== 'remove'), v.edges) }));
  }, []);
  const onDelete = useCallback(({ nodes, edges }: { nodes: PoseFlowNode[]; edges: PoseFlowEdge[] }): void => {
    edit({ kind: 'delete', nodes, edges });
  }, [edit]);
  const onConnect = useCallback((connection: Connection): void => edit({ kind: 'connect', connection }), [edit]);
  const isValidConnection = useCallback<IsValidConnection<PoseFlowEdge>>(
    (c) => checkConnection(latest.current, registry, c).ok, [registry]);
  const onConnectEnd = useCallback<OnConnectEnd>((_event, state) => {
    if (state.isValid !== false || state.fromNode === null || state.toNode === null || state.fromHandle === null) return;
    const byFlowId = nodeIndexByFlowId(latest.current);
    const a = latest.current.nodes[byFlowId.get(state.fromNode.id) ?? -1]?.id;
    const b = latest.current.nodes[byFlowId.get(state.toNode.id) ?? -1]?.id;
    if (a === undefined || b === undefined) return;
    const ends = state.fromHandle.type === 'source' ? { source: a, target: b } : { source: b, target: a };
    const check = checkConnection(latest.current, registry, ends);
    if (!check.ok) notify(refusalDiagnostic(ends, check));
  }, [registry, notify]);

  const add = useCallback((spec: PaletteNodeSpec, at?: { x: number; y: number }): void => {
    emit(addNodeTransaction(latest.current, spec, at).transaction);
  }, [emit]);
  const onDragOver = (event: DragEvent): void => {
    if (!event.dataTransfer.types.includes(PALETTE_MIME)) return;
    event.preventDefault();
    event.dataTransfer.dropEffect = 'copy';
  };
  const onDrop = (event: DragEvent): void => {
    const spec = paletteSpecFromText(event.dataTransfer.getData(PALETTE_MIME), items);
    if (spec === null) return;
    event.preventDefault();
    add(spec, screenToFlowPosition({ x: event.clientX, y: event.clientY }));
  };

  const copy = (): void => {
    if (selection.nodes.length === 0) return;
    setClipboard(copyNodes(latest.current, selection.nodes));
    pastes.current = 0;
  };
  const paste = (): void => {
    if (clipboard === null || clipboard.nodes.length === 0) return;
    pastes.current += 1;
    const offset = { x: 40 * pastes.current, y: 40 * pastes.current };
    emit(pasteTransaction(latest.current, clipboard, offset).transaction);
  };
  const removeSelected = (): void => emit(deleteTransaction(latest.current, selection.nodes, selection.edges));
  const derive = (): void => {
    if (skeleton === undefined) return;
    const why = run(deriveTransaction(latest.current, registry, skeleton));
    if (why !== null) setToast({ message: `Cannot derive a graph: ${why}` });
  };
  const onKeyDown = (event: KeyboardEvent): void => {
    if (!(event.ctrlKey || event.metaKey) || isTextField(event.target)) return;
    if (event.key === 'c') copy();
    else if (event.key === 'v') paste();
    else return;
    event.preventDefault();
  };

  const actions = useMemo<PoseGraphActions>(() => ({
    params: graph.params ?? {},
    commitWeight: (index, text) => {
      const result = weightTransaction(latest.current, index, text);
      return !result.ok && result.reason === 'the weight is unchanged' ? null : run(result);
    },
    rename: (id, to) => {
      const result = renameTransaction(latest.current, id, to);
      return !result.ok && result.reason === 'the name is unchanged' ? null : run(result);
    },
    toggleFlag: (id, flag) => emit(flagTransaction(latest.current, id, flag)),
  }), [graph.params, run, emit]);

  const nothingSelected = selection.nodes.length === 0 && selection.edges.length === 0;
  return (
    <div className="pg-editor" data-testid="pg-editor" onKeyDown={onKeyDown}>
      <div className="pg-toolbar" role="toolbar">
        <button type="button" data-testid="pg-auto-layout" onClick={() => emit(autoLayoutTransaction(latest.current))}>Auto-layout</button>
        <button
          type="button"
          data-testid="pg-derive"
          disabled={skeleton === undefined}
          title={skeleton === undefined ? 'Needs the character\'s skeleton' : 'Replace the graph by the automatic derivation from its choreographers (blends, filters and probes are not kept)'}
          onClick={derive}
        >Derive graph</button>
        <button type="button" data-testid="pg-copy" disabled={selection.nodes.length === 0} onClick={copy}>Copy</button>
        <button type="button" data-testid="pg-paste" disabled={clipboard === null} onClick={paste}>Paste</button>
        <button type="button" data-testid="pg-delete" disabled={nothingSelected} onClick={removeSelected}>Delete</button>
      </div>
      <div className="pg-body">
        <PosePalette items={items} onAdd={add} />
        <div className="pg-canvas" data-testid="pg-canvas" onDragOver={onDragOver} onDrop={onDrop}>
          <PoseGraphActionsContext.Provider value={actions}>
            <ReactFlow<PoseFlowNode, PoseFlowEdge>
              nodes={current.nodes}
              edges={current.edges}
              nodeTypes={nodeTypes}
              edgeTypes={edgeTypes}
              onNodesChange={onNodesChange}
              onEdgesChange={onEdgesChange}
              onDelete={onDelete}
              onConnect={onConnect}
              onConnectEnd={onConnectEnd}
              isValidConnection={isValidConnection}
              deleteKeyCode={['Delete', 'Backspace']}
              minZoom={0.2}
              fitView
            >
              <Background />
              <Controls />
              <MiniMap pannable zoomable />
            </ReactFlow>
          </PoseGraphActionsContext.Provider>
        </div>
      </div>
      {derived.graphDiagnostics.length > 0 && (
        <ul className="pg-graph-diagnostics" data-testid="pg-graph-diagnostics">
          {derived.graphDiagnostics.map((d, i) => (
            <li key={i} className={`pg-graph-diagnostic pg-graph-diagnostic--${d.severity}`} data-testid="pg-graph-diagnostic" title={d.code}>{d.message}</li>
          ))}
        </ul>
      )}
      {toast !== null && (
        <div className="pg-toast" role="status" data-testid="pg-toast" data-code={toast.code}>
          <span className="pg-toast-message">{toast.message}</span>
          <button type="button" className="pg-toast-close" data-testid="pg-toast-close" onClick={() => setToast(null)} aria-label="Dismiss">×</button>
        </div>
      )}
    </div>
  );
}

/** The pose graph editor (its own React Flow provider: one store per editor instance). */
export function PoseGraphEditor(props: PoseGraphEditorProps) {
  return (
    <ReactFlowProvider>
      <PoseGraphCanvas {...props} />
    </ReactFlowProvider>
  );
}
