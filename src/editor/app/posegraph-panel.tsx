/**
 * The pose graph tab: the chosen character type's graph in the pose graph editor
 * (src/editor/posegraph), with the document's diagnostics for it, and the parameter
 * sliders beside it. Graph edits arrive relative to the graph and are applied under
 * `['characterTypes', i, 'posegraph']` as one transaction each; a slider drag is one merged
 * transaction (its defaults go straight to the running coordinators, see scene-runner.ts).
 * Selecting one node or edge selects it in the document store, for the inspector.
 */
import { useCallback, useMemo, useRef } from 'react';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import { skeletonForType } from '../../core/scene/index.ts';
import { posegraphEdgeIds } from '../document/index.ts';
import { graphRelativeDiagnostics, ParamSliders, PoseGraphEditor, type GraphChange, type PoseGraphSelection } from '../posegraph/index.ts';
import { indexById, paramSliderTransaction, posegraphTransaction } from './doc-edits.ts';
import { useApp, useDoc, useUi } from './session-context.ts';

/** The pose graph tab. */
export function PoseGraphPanel() {
  const { session, ui } = useApp();
  const types = useDoc((s) => s.doc.characterTypes);
  const diagnostics = useDoc((s) => s.diagnostics);
  const chosen = useUi((s) => s.characterType);
  const found = chosen === null ? -1 : indexById(types, chosen);
  const typeIndex = found >= 0 ? found : 0;
  const type = types[typeIndex];
  const graph = type?.posegraph as PoseGraphDef | undefined;
  const typeId = type?.id;
  const gesture = useRef(1);

  const graphDiagnostics = useMemo<Diagnostic[]>(
    () => graphRelativeDiagnostics(diagnostics, ['characterTypes', typeIndex, 'posegraph']), [diagnostics, typeIndex]);
  const skeleton = useMemo(() => (type === undefined ? undefined : skeletonForType(type)), [type]);
  const onChange = useCallback((changes: readonly GraphChange[], label: string): void => {
    session.apply(posegraphTransaction(typeIndex, changes, label));
  }, [session, typeIndex]);
  const onSelect = useCallback((sel: PoseGraphSelection): void => {
    if (typeId === undefined) return;
    const store = session.store.getState();
    const g = store.doc.characterTypes[typeIndex]?.posegraph;
    if (sel.nodes.length === 1 && sel.edges.length === 0) store.select({ kind: 'posegraphNode', characterType: typeId, id: sel.nodes[0] });
    else if (sel.nodes.length === 0 && sel.edges.length === 1 && g !== undefined) {
      const id = posegraphEdgeIds(g.edges)[sel.edges[0]];
      if (id !== undefined) store.select({ kind: 'posegraphEdge', characterType: typeId, id });
    }
  }, [session, typeIndex, typeId]);
  const onParam = useCallback((name: string, value: number): void => {
    const tx = paramSliderTransaction(session.store.getState().doc, typeIndex, name, value, gesture.current);
    if (tx !== null) session.apply(tx);
  }, [session, typeIndex]);
  const values = useMemo(() => {
    const params = graph?.params ?? {};
    return Object.fromEntries(Object.keys(params).map((k) => [k, params[k].default]));
  }, [graph?.params]);

  if (type === undefined || graph === undefined || skeleton === undefined) {
    return <div className="ed-note" data-testid="pg-panel-empty">The scene has no character type with a pose graph.</div>;
  }
  const endGesture = (): void => { gesture.current += 1; };
  return (
    <div className="ed-posegraph" data-testid="pg-panel">
      <div className="ed-posegraph-main">
        <PoseGraphEditor key={type.id} graph={graph} registry={session.env.validation.registry} diagnostics={graphDiagnostics}
          skeleton={skeleton} onChange={onChange} onSelect={onSelect} />
      </div>
      <aside className="ed-posegraph-side">
        <label className="ed-row">
          <span className="ed-row-label">type</span>
          <select data-testid="pg-type-select" value={type.id} onChange={(e) => ui.getState().showCharacterType(e.target.value)}>
            {types.map((t) => <option key={t.id} value={t.id}>{t.id}</option>)}
          </select>
        </label>
        <h3 className="ed-panel-subtitle">Parameters <small>live</small></h3>
        <div onPointerUp={endGesture} onKeyUp={endGesture} onBlur={endGesture}>
          <ParamSliders params={graph.params ?? {}} values={values} onParam={onParam} />
        </div>
      </aside>
    </div>
  );
}
