/**
 * `<Viewport sim doc overlays selection onSelect onMove />`: the editor's 3-D viewport as a
 * React component. It owns the canvas, the speech-bubble layer over it, a toggle per overlay
 * and the requestAnimationFrame loop that calls the viewport's draw(); the caller steps the
 * simulation (React never drives it). The framework-free viewport (editor-viewport.ts) is
 * made once per mount and handed to `onViewport` (for the inspector's contributions table,
 * saving the camera view, palette drops); a new `sim` or `doc` goes to its setScene.
 */
import { useEffect, useRef, useState, type CSSProperties, type DragEvent } from 'react';
import type { SceneDocument, SceneSimulation } from '../../runtime/scene/index.ts';
import { createEditorViewport, type EditorViewport, type ViewportCallbacks } from './editor-viewport.ts';
import { DEFAULT_OVERLAYS, OVERLAY_NAMES, type OverlayName, type OverlayState } from './overlay.ts';
import type { PickKind } from './pick-proxies.ts';

/** The toggles' labels. */
const OVERLAY_LABELS: Readonly<Record<OverlayName, string>> = {
  shadows: 'Shadows', contributions: 'Contributions', navmesh: 'Navmesh', paths: 'Paths', triggers: 'Triggers', speech: 'Speech', held: 'Held',
};
const PICK_KINDS: readonly string[] = ['character', 'smartObject', 'prop'] satisfies PickKind[];

/** Props of {@link Viewport}. */
export interface ViewportProps extends ViewportCallbacks {
  readonly sim: SceneSimulation;
  readonly doc: SceneDocument;
  /**
   * Which overlays are on. With `onOverlayChange` the component is controlled (the toggles
   * call it); without, this is where its own toggles start.
   */
  readonly overlays?: Partial<OverlayState>;
  readonly onOverlayChange?: (name: OverlayName, on: boolean) => void;
  /** The editor's selection (any kind; characters, smart objects and props are highlighted). */
  readonly selection?: { readonly kind: string; readonly id: string } | null;
  /** A palette item dropped on the viewport: the ground point under the drop. */
  readonly onDropAt?: (point: [number, number, number], event: DragEvent<HTMLDivElement>) => void;
  /** Gets the viewport once made (null when unmounted). */
  readonly onViewport?: (viewport: EditorViewport | null) => void;
  readonly style?: CSSProperties;
}

const ROOT_STYLE: CSSProperties = { position: 'relative', width: '100%', height: '100%', minHeight: 120, overflow: 'hidden', background: '#dfe6ee' };
const CANVAS_STYLE: CSSProperties = { display: 'block', width: '100%', height: '100%', touchAction: 'none' };
const LABELS_STYLE: CSSProperties = { position: 'absolute', inset: 0, pointerEvents: 'none', overflow: 'hidden' };
const BAR_STYLE: CSSProperties = { position: 'absolute', top: 6, left: 6, display: 'flex', flexWrap: 'wrap', gap: 4 };
const toggleStyle = (on: boolean): CSSProperties => ({
  font: '11px system-ui, sans-serif', padding: '2px 7px', borderRadius: 4, cursor: 'pointer',
  border: '1px solid #8a939c', background: on ? '#1f2933' : 'rgba(255,255,255,0.85)', color: on ? '#fff' : '#1f2933',
});

/** The editor's 3-D viewport (see the file comment). */
export function Viewport(props: ViewportProps) {
  const { sim, doc, overlays, onOverlayChange, selection, onDropAt, onViewport, style } = props;
  const rootRef = useRef<HTMLDivElement>(null);
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const labelsRef = useRef<HTMLDivElement>(null);
  const viewportRef = useRef<EditorViewport | null>(null);
  const sceneRef = useRef({ sim, doc });
  const [own, setOwn] = useState<OverlayState>(() => ({ ...DEFAULT_OVERLAYS, ...overlays }));
  const shown: OverlayState = onOverlayChange !== undefined ? { ...DEFAULT_OVERLAYS, ...overlays } : own;
  const callbacks: ViewportCallbacks = { onSelect: props.onSelect, onMove: props.onMove };
  const callbacksRef = useRef(callbacks);
  callbacksRef.current = callbacks;
  const onViewportRef = useRef(onViewport);
  onViewportRef.current = onViewport;

  // the viewport, its draw loop and its size: once per mount
  useEffect(() => {
    const canvas = canvasRef.current, root = rootRef.current, labels = labelsRef.current;
    if (canvas === null || root === null || labels === null) return;
    const w = Math.max(1, root.clientWidth), h = Math.max(1, root.clientHeight);
    const { sim: s, doc: d } = sceneRef.current;
    const vp = createEditorViewport(canvas, { sim: s, doc: d, labels, width: w, height: h, ...callbacksRef.current });
    canvas.style.width = '100%';
    canvas.style.height = '100%';
    viewportRef.current = vp;
    onViewportRef.current?.(vp);
    let raf = 0;
    const loop = (): void => { vp.draw(); raf = requestAnimationFrame(loop); };
    raf = requestAnimationFrame(loop);
    const resize = new ResizeObserver(() => vp.resize(Math.max(1, root.clientWidth), Math.max(1, root.clientHeight)));
    resize.observe(root);
    return () => {
      cancelAnimationFrame(raf);
      resize.disconnect();
      viewportRef.current = null;
      onViewportRef.current?.(null);
      vp.dispose();
    };
  }, []);

  useEffect(() => {
    const before = sceneRef.current;
    sceneRef.current = { sim, doc };
    if (before.sim !== sim || before.doc !== doc) viewportRef.current?.setScene(sim, doc);
  }, [sim, doc]);

  useEffect(() => { viewportRef.current?.setCallbacks(callbacksRef.current); });

  const overlayKey = OVERLAY_NAMES.map((n) => (shown[n] ? '1' : '0')).join('');
  useEffect(() => {
    const vp = viewportRef.current;
    if (vp === null) return;
    for (let i = 0; i < OVERLAY_NAMES.length; i++) vp.setOverlay(OVERLAY_NAMES[i], overlayKey[i] === '1');
  }, [overlayKey]);

  const selKind = selection?.kind, selId = selection?.id;
  useEffect(() => {
    const vp = viewportRef.current;
    if (vp === null) return;
    vp.select(selKind !== undefined && selId !== undefined && PICK_KINDS.includes(selKind) ? { kind: selKind as PickKind, id: selId } : null);
  }, [selKind, selId, sim]);

  const toggle = (name: OverlayName): void => {
    const on = !shown[name];
    if (onOverlayChange !== undefined) onOverlayChange(name, on);
    else setOwn((o) => ({ ...o, [name]: on }));
  };
  const drop = onDropAt === undefined ? undefined : (e: DragEvent<HTMLDivElement>): void => {
    e.preventDefault();
    const p = viewportRef.current?.placeAt(e.clientX, e.clientY);
    if (p) onDropAt(p, e);
  };

  return (
    <div ref={rootRef} style={{ ...ROOT_STYLE, ...style }} data-testid="viewport"
      onDragOver={drop === undefined ? undefined : (e) => e.preventDefault()} onDrop={drop}>
      <canvas ref={canvasRef} width={480} height={360} style={CANVAS_STYLE} data-testid="viewport-canvas" />
      <div ref={labelsRef} style={LABELS_STYLE} data-testid="viewport-labels" />
      <div style={BAR_STYLE} role="toolbar" aria-label="Overlays">
        {OVERLAY_NAMES.map((name) => (
          <button key={name} type="button" style={toggleStyle(shown[name])} aria-pressed={shown[name]}
            data-testid={`viewport-overlay-${name}`} onClick={() => toggle(name)}>{OVERLAY_LABELS[name]}</button>
        ))}
      </div>
    </div>
  );
}
