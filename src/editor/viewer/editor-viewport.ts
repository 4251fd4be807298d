/**
 * The editor's 3-D viewport (framework-free): the running scene drawn from a SceneSimulation
 * in this thread (characters straight from the world), an orbit camera starting at the
 * document's camera, picking (click selects a character, smart object or prop; dragging the
 * selected one moves it on the ground and reports where it was let go), a ground point for
 * palette drops, and the overlays of overlay.ts, each toggled on its own. The caller steps
 * the simulation; `draw()` draws its current frame and allocates nothing.
 */
import * as THREE from 'three';
import { applySceneLighting } from '../../runtime/embed/scene-props-view.ts';
import type { SceneDocument, SceneSimulation } from '../../runtime/scene/index.ts';
import { createViewer, type Viewer } from '../../viewer/index.ts';
import type { ContributionRow } from './contributions.ts';
import { createOrbitCamera, type CameraView } from './orbit-camera.ts';
import { DEFAULT_OVERLAYS, type OverlayName, type OverlayState } from './overlay.ts';
import { cameraRayAt, pickProxy, rayPlanePoint, type PickKind, type PickTarget } from './pick-proxies.ts';
import { attachPointerInput } from './pointer-input.ts';
import { createViewportContent, type ViewportContent } from './viewport-content.ts';

/** What the viewport tells its owner. */
export interface ViewportCallbacks {
  /** The user clicked something (null: empty ground). */
  readonly onSelect?: (target: PickTarget | null) => void;
  /** The user dragged `kind` `id` and let it go at `position` (world metres); the caller makes it a document change. */
  readonly onMove?: (kind: PickKind, id: string, position: [number, number, number]) => void;
}

/** Options of {@link createEditorViewport}. */
export interface EditorViewportOptions extends ViewportCallbacks {
  readonly sim: SceneSimulation;
  readonly doc: SceneDocument;
  /** An element over the canvas for the speech bubbles (none: no speech overlay). */
  readonly labels?: HTMLElement;
  /** Overlays on at the start (the rest as DEFAULT_OVERLAYS). */
  readonly overlays?: Partial<OverlayState>;
  /** Drawing size in CSS pixels (default: the canvas's width and height attributes). */
  readonly width?: number;
  readonly height?: number;
}

/** The viewport. */
export interface EditorViewport {
  readonly viewer: Viewer;
  /** What it draws now (rebuilt by setScene). */
  readonly content: ViewportContent;
  /** Draws the simulation's current frame. Allocates: no. */
  draw(): void;
  /** Shows another simulation (after an edit); the camera, overlays and selection (where it still exists) stay. */
  setScene(sim: SceneSimulation, doc: SceneDocument): void;
  setOverlay(name: OverlayName, on: boolean): void;
  overlays(): OverlayState;
  /** Selects from outside (the outliner): highlights it, without calling onSelect. */
  select(target: PickTarget | null): void;
  selection(): PickTarget | null;
  /** The camera as the document's `camera` saves it. */
  cameraView(): CameraView;
  setCameraView(view: NonNullable<SceneDocument['camera']>): void;
  /** The ground point (y = 0) under a pointer position, for a palette drop; null when the ray misses the ground. */
  placeAt(clientX: number, clientY: number): [number, number, number] | null;
  /** What a click at a pointer position would select. */
  pickAt(clientX: number, clientY: number): PickTarget | null;
  /** The contributions table of a character (per joint, each choreographer's share). */
  contributions(characterId: string): ContributionRow[] | undefined;
  /** Changes the drawing size (CSS pixels). */
  resize(width: number, height: number): void;
  /** Replaces the callbacks (a React wrapper passes its latest props). */
  setCallbacks(callbacks: ViewportCallbacks): void;
  dispose(): void;
}

/** Builds the viewport on `canvas`. Bind-time: allocates. Throws without WebGL2 (as createViewer). */
export function createEditorViewport(canvas: HTMLCanvasElement, options: EditorViewportOptions): EditorViewport {
  let width = options.width ?? canvas.width, height = options.height ?? canvas.height;
  const viewer = createViewer(canvas, { width, height });
  applySceneLighting(viewer);
  const camera = viewer.camera;
  camera.aspect = width / height;
  const orbit = createOrbitCamera(camera, canvas, options.doc.camera);
  let callbacks: ViewportCallbacks = { onSelect: options.onSelect, onMove: options.onMove };
  let overlayState: OverlayState = { ...DEFAULT_OVERLAYS, ...options.overlays };
  let selected: PickTarget | null = null;
  let doc = options.doc;
  let content = createViewportContent({ sim: options.sim, doc: options.doc, labels: options.labels });
  viewer.scene.add(content.root);
  content.setOverlays(overlayState);
  const ray = new THREE.Ray();

  const rayAt = (clientX: number, clientY: number): THREE.Ray => {
    camera.updateMatrixWorld();
    cameraRayAt(camera, canvas.getBoundingClientRect(), clientX, clientY, ray);
    return ray;
  };
  const select = (target: PickTarget | null): void => {
    selected = target !== null && content.proxyOf(target) !== undefined ? { kind: target.kind, id: target.id } : null;
    content.setSelection(selected);
  };
  const detachPointer = attachPointerInput(canvas, {
    controls: orbit.controls,
    pick: (x, y) => pickProxy(rayAt(x, y), content.proxies),
    groundAt: (x, y, h, out) => rayPlanePoint(rayAt(x, y), h, out),
    selection: () => selected,
    clicked(target) {
      select(target);
      callbacks.onSelect?.(selected);
    },
    dragStart(target, out) {
      if (target.kind === 'character') {
        const c = content.characters.byId(target.id);
        if (c === undefined) return false;
        out.copy(c.view.object.position);
        return true;
      }
      const o = content.objects.find(target.kind, target.id);
      if (o === undefined || o.holder !== null) return false;
      if (o.isSmall) out.copy(o.object.position);
      else { const p = doc.smartObjects.find((s) => s.id === target.id)?.position ?? [0, 0, 0]; out.set(p[0], p[1], p[2]); }
      return true;
    },
    dragTo: (target, x, z) => content.setDragged(target, x, z),
    dragEnd(target, position) {
      content.setDragged(null);
      if (position !== null) callbacks.onMove?.(target.kind, target.id, [position[0], position[1], position[2]]);
    },
  });

  return {
    viewer,
    get content() { return content; },
    draw() {
      content.update(camera, width, height);
      viewer.render();
    },
    setScene(sim, next) {
      content.dispose();
      doc = next;
      content = createViewportContent({ sim, doc, labels: options.labels });
      viewer.scene.add(content.root);
      content.setOverlays(overlayState);
      select(selected);
    },
    setOverlay(name, on) {
      overlayState = { ...overlayState, [name]: on };
      content.setOverlays(overlayState);
    },
    overlays: () => overlayState,
    select,
    selection: () => selected,
    cameraView: () => orbit.view(),
    setCameraView: (view) => orbit.setView(view),
    placeAt(clientX, clientY) {
      const out = new THREE.Vector3();
      return rayPlanePoint(rayAt(clientX, clientY), 0, out) ? [out.x, 0, out.z] : null;
    },
    pickAt: (clientX, clientY) => pickProxy(rayAt(clientX, clientY), content.proxies),
    contributions: (id) => content.contributions(id),
    resize(w, h) {
      width = w; height = h;
      viewer.renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    setCallbacks(next) { callbacks = next; },
    dispose() {
      detachPointer();
      orbit.dispose();
      content.dispose();
      viewer.dispose();
    },
  };
}
