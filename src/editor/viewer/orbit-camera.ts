/**
 * The viewport's camera control: three's OrbitControls around a target, starting at the
 * document's camera (or the runtime's default view), without damping, so a still scene
 * draws the same picture every frame. `view()` gives the camera as the scene document saves
 * it (position, target, vertical field of view in degrees).
 */
import type * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { applySceneCamera, DEFAULT_SCENE_CAMERA } from '../../runtime/embed/scene-props-view.ts';
import type { SceneDocument } from '../../runtime/scene/index.ts';

/** A camera view as the scene document's `camera` holds it. */
export interface CameraView {
  readonly position: [number, number, number];
  readonly target: [number, number, number];
  /** Vertical field of view, degrees. */
  readonly fov: number;
}

/** The orbit camera. */
export interface OrbitCamera {
  readonly controls: OrbitControls;
  /** The camera's view now. */
  view(): CameraView;
  /** Moves the camera to a saved view. */
  setView(view: NonNullable<SceneDocument['camera']>): void;
  dispose(): void;
}

/** Rounds to a millimetre (or a thousandth of a degree), so saved views stay short and stable. */
function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}

/** The view of `camera` looking at `target`, rounded for saving. */
export function cameraViewOf(camera: THREE.PerspectiveCamera, target: THREE.Vector3): CameraView {
  const p = camera.position;
  return { position: [round(p.x), round(p.y), round(p.z)], target: [round(target.x), round(target.y), round(target.z)], fov: round(camera.fov) };
}

/** Puts `camera` under orbit control on `element`, starting at `start`. Bind-time: allocates. */
export function createOrbitCamera(camera: THREE.PerspectiveCamera, element: HTMLElement, start: SceneDocument['camera']): OrbitCamera {
  const controls = new OrbitControls(camera, element);
  controls.enableDamping = false;
  controls.screenSpacePanning = true;
  controls.maxPolarAngle = Math.PI * 0.495; // never under the ground
  const setView = (view: NonNullable<SceneDocument['camera']>): void => {
    applySceneCamera(camera, view);
    controls.target.set(view.target[0], view.target[1], view.target[2]);
    controls.update();
  };
  setView(start ?? { position: [...DEFAULT_SCENE_CAMERA.position], target: [...DEFAULT_SCENE_CAMERA.target], fov: DEFAULT_SCENE_CAMERA.fov });
  return {
    controls,
    view: () => cameraViewOf(camera, controls.target),
    setView,
    dispose: () => controls.dispose(),
  };
}
