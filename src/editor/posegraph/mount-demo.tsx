/**
 * `mountPoseGraphDemo(el)`: the pose graph editor on its own, for a page of the app to show
 * it: the default character type's graph (or one given), the standard registry, live
 * validation shown on the nodes, undo and redo, the parameter sliders, and whether the
 * graph the runtime would run (solo and mute applied) is valid.
 */
import { useCallback, useMemo, useState } from 'react';
import { createRoot } from 'react-dom/client';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { validatePoseGraph, type PoseGraphDef } from '../../core/posegraph/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../core/skeleton/index.ts';
import { loadPoseEnv } from '../../runtime/scene/index.ts';
import { createDemoHistory, recordEdit, redoEdit, undoEdit } from './demo-history.ts';
import { effectiveGraph } from './effective-graph.ts';
import { withoutEditorFlags } from './editor-layout.ts';
import type { PoseGraphSelection } from './flow-merge.ts';
import type { GraphChange } from './graph-change.ts';
import { paramDefaultTransaction } from './param-edits.ts';
import { ParamSliders } from './param-sliders.tsx';
import { PoseGraphEditor } from './pose-graph-editor.tsx';

/** Options for {@link mountPoseGraphDemo}. */
export interface PoseGraphDemoOptions {
  /** The graph to edit; default: the `posegraph` of the character type at `url`. */
  readonly graph?: PoseGraphDef;
  /** A character type JSON; default `assets/character-types/default.json` (relative to the page). */
  readonly url?: string;
}

/** A mounted demo. */
export interface PoseGraphDemoHandle {
  /** Unmounts the demo's React root. */
  dispose(): void;
}

interface DemoProps {
  readonly initial: PoseGraphDef;
  readonly registry: PoseNodeRegistry;
  readonly skeleton: SkeletonDef;
}

function PoseGraphDemo({ initial, registry, skeleton }: DemoProps) {
  const [history, setHistory] = useState(() => createDemoHistory(initial));
  const [values, setValues] = useState<Readonly<Record<string, number>>>({});
  const [selection, setSelection] = useState<PoseGraphSelection>({ nodes: [], edges: [] });
  const graph = history.graph;
  const diagnostics = useMemo(() => validatePoseGraph(withoutEditorFlags(graph), registry, skeleton).diagnostics, [graph, registry, skeleton]);
  const runtime = useMemo(() => validatePoseGraph(effectiveGraph(graph), registry, skeleton), [graph, registry, skeleton]);
  const onChange = useCallback((changes: readonly GraphChange[], label: string) => setHistory((h) => recordEdit(h, changes, label)), []);
  const onDefault = useCallback((name: string, value: number) => {
    const result = paramDefaultTransaction(history.graph, name, value);
    if (result.ok) onChange(result.transaction.changes, result.transaction.label);
  }, [history.graph, onChange]);
  const undoLabel = history.past.at(-1)?.label;
  const redoLabel = history.future[0]?.label;
  return (
    <div className="pg-demo" data-testid="pg-demo">
      <div className="pg-demo-bar">
        <button type="button" data-testid="pg-demo-undo" disabled={undoLabel === undefined} onClick={() => setHistory(undoEdit)}>
          {undoLabel === undefined ? 'Undo' : `Undo ${undoLabel}`}
        </button>
        <button type="button" data-testid="pg-demo-redo" disabled={redoLabel === undefined} onClick={() => setHistory(redoEdit)}>
          {redoLabel === undefined ? 'Redo' : `Redo ${redoLabel}`}
        </button>
        <span data-testid="pg-demo-runtime-status" className={runtime.ok ? 'pg-demo-status--ok' : 'pg-demo-status--error'}>
          {runtime.ok ? 'The runtime graph is valid' : `The runtime graph has ${runtime.diagnostics.length} problem(s)`}
        </span>
        <span data-testid="pg-demo-selection">
          {selection.nodes.length + selection.edges.length === 0 ? 'Nothing selected' : `Selected: ${[...selection.nodes, ...selection.edges.map((e) => `edge ${e}`)].join(', ')}`}
        </span>
      </div>
      <div className="pg-demo-main">
        <PoseGraphEditor graph={graph} registry={registry} diagnostics={diagnostics} skeleton={skeleton} onChange={onChange} onSelect={setSelection} />
      </div>
      <aside className="pg-demo-side">
        <ParamSliders params={graph.params ?? {}} values={values} onParam={(name, v) => setValues((m) => ({ ...m, [name]: v }))} onDefault={onDefault} />
      </aside>
    </div>
  );
}

async function loadGraph(options: PoseGraphDemoOptions): Promise<PoseGraphDef> {
  if (options.graph !== undefined) return options.graph;
  const response = await fetch(options.url ?? 'assets/character-types/default.json');
  if (!response.ok) throw new Error(`[posegraph-editor] could not load ${response.url}: ${response.status}`);
  const type = (await response.json()) as { posegraph?: PoseGraphDef };
  if (type.posegraph === undefined) throw new Error(`[posegraph-editor] ${response.url} has no posegraph`);
  return type.posegraph;
}

/**
 * Mounts the demo into `el` (which needs a width and a height) once the registry (Rapier
 * included) and the graph have loaded. Returns a handle whose `dispose()` unmounts it.
 */
export async function mountPoseGraphDemo(el: HTMLElement, options: PoseGraphDemoOptions = {}): Promise<PoseGraphDemoHandle> {
  const [{ registry }, graph] = await Promise.all([loadPoseEnv(), loadGraph(options)]);
  const skeleton = createReferenceHumanoid();
  const root = createRoot(el);
  root.render(<PoseGraphDemo initial={graph} registry={registry} skeleton={skeleton} />);
  return { dispose: () => root.unmount() };
}
