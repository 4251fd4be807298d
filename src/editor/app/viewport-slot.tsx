/**
 * Where the 3-D viewer sits in the app: the one module that knows which viewer it is. Today
 * it is the editor viewport of src/editor/viewer (`<Viewport>`: orbit camera, picking, drag
 * to move, overlays), fed the running simulation and the scene it runs; clicks select in the
 * document store and a drag's release becomes a document edit (which re-simulates); "Save
 * view" makes the orbit camera's view the scene's camera. Before
 * the first valid scene there is nothing to draw, and the slot says so.
 */
import { useCallback, useRef } from 'react';
import type { SceneDocument, SceneSimulation } from '../../runtime/scene/index.ts';
import { selectionExists, type Selection } from '../document/index.ts';
import { Viewport, type EditorViewport, type PickKind, type PickTarget } from '../viewer/index.ts';
import { indexById } from './doc-edits.ts';
import { useApp, useDoc, useRunner } from './session-context.ts';

/** The document list of each pickable kind. */
const LISTS: Readonly<Record<PickKind, 'characters' | 'smartObjects' | 'props'>> = { character: 'characters', smartObject: 'smartObjects', prop: 'props' };

/** The viewport of the running scene, or a note when nothing runs. */
export function ViewportSlot() {
  const { session } = useApp();
  const sim = useRunner((s) => s.sim);
  const scene = useRunner((s) => s.scene);
  const selection = useDoc((s) => s.selection);

  const onSelect = useCallback((target: PickTarget | null): void => {
    const { doc, select } = session.store.getState();
    const next: Selection | null = target === null ? null : { kind: target.kind, id: target.id };
    select(next !== null && selectionExists(doc, next) ? next : null);
  }, [session]);
  const onMove = useCallback((kind: PickKind, id: string, position: [number, number, number]): void => {
    const doc = session.store.getState().doc;
    const list = LISTS[kind];
    const i = indexById(doc[list], id);
    if (i < 0) return;
    const at = position.map((v) => Math.round(v * 1000) / 1000);
    session.apply({ label: `Move ${id}`, changes: [{ op: 'set', path: [list, i, 'position'], value: at }] });
  }, [session]);

  return (
    <div className="ed-viewport" data-testid="viewport-slot">
      {sim !== null && scene !== null
        ? <RunningViewport sim={sim} scene={scene} selection={selection} onSelect={onSelect} onMove={onMove} />
        : <div className="ed-viewport-empty" data-testid="viewport-empty">No valid scene to run: see the problems.</div>}
    </div>
  );
}

interface RunningViewportProps {
  readonly sim: SceneSimulation;
  readonly scene: SceneDocument;
  readonly selection: Selection | null;
  readonly onSelect: (target: PickTarget | null) => void;
  readonly onMove: (kind: PickKind, id: string, position: [number, number, number]) => void;
}

function RunningViewport({ sim, scene, selection, onSelect, onMove }: RunningViewportProps) {
  const { session } = useApp();
  const viewport = useRef<EditorViewport | null>(null);
  const onViewport = useCallback((v: EditorViewport | null) => { viewport.current = v; }, []);
  // The orbit camera's view becomes the scene's camera (where every viewer of it starts): an
  // undoable edit that the running simulation does not read, so nothing re-simulates.
  const saveView = (): void => {
    const v = viewport.current;
    if (v === null) return;
    session.apply({ label: 'Save camera view', changes: [{ op: 'set', path: ['camera'], value: v.cameraView() }] });
  };
  return (
    <>
      <Viewport sim={sim} doc={scene} selection={selection} onSelect={onSelect} onMove={onMove} onViewport={onViewport} />
      <button type="button" className="ed-save-view" data-testid="viewport-save-view" onClick={saveView} title="Start every viewer of this scene from this camera view">Save view</button>
    </>
  );
}
