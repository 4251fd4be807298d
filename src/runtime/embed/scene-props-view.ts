/**
 * The pieces of a scene document's picture that every view of it shares (the runtime's
 * scene view, the editor's viewport): the lighting and fog for a scene-sized stage, the
 * document's camera, the environment's boxes, smart objects' seats, props and thrown balls
 * as meshes, and the characters' colours. Each function makes three.js objects and hands
 * them to the caller, who adds them to a scene and frees them (disposeMeshes). Bind-time:
 * these allocate; none is called per frame.
 */
import * as THREE from 'three';
import type { Viewer } from '../../viewer/index.ts';
import type { SceneDocument } from '../scene/index.ts';

/** Limb colours of the characters, by their index in id order (sRGB hex). */
export const CHARACTER_COLORS: readonly number[] = [0x4f7bd9, 0xd9734f, 0x4fae7b, 0xb04fd9, 0xd9c24f, 0x4fc2d9, 0xd94f8a, 0x7b8a4f];

/** The colour of the character at `index` (id order). */
export function characterColor(index: number): number {
  return CHARACTER_COLORS[index % CHARACTER_COLORS.length];
}

/** Where a document without a camera is seen from. */
export const DEFAULT_SCENE_CAMERA = { position: [0, 10, 14], target: [0, 0.8, 0], fov: 45 } as const;

const ENVIRONMENT_COLOR = 0x8a939c;
const SEAT_COLOR = 0x8d6e63;
/** A seat's box (metres): wide, deep, thin. */
const SEAT_SIZE = [0.45, 0.06, 0.45] as const;
/** A prop's box (metres): phone-sized. */
export const PROP_SIZE = [0.07, 0.14, 0.02] as const;
const PROP_COLOR = 0x2d3340;
const BALL_COLOR = 0xe0533d;

/**
 * Sets up the viewer for a scene-sized stage: fog far enough for a plaza, and the key
 * light's shadow covering 28 m square.
 */
export function applySceneLighting(viewer: Viewer): void {
  const scene = viewer.scene;
  const background = (scene.background as THREE.Color).getHex();
  scene.fog = new THREE.Fog(background, 25, 70);
  scene.traverse((o) => {
    if (o instanceof THREE.DirectionalLight) {
      const cam = o.shadow.camera;
      cam.left = -14; cam.right = 14; cam.top = 14; cam.bottom = -14; cam.far = 40;
      o.position.set(6, 12, 8);
      o.shadow.mapSize.set(2048, 2048);
      cam.updateProjectionMatrix();
    }
  });
}

/** Points `camera` as the document's camera says (or {@link DEFAULT_SCENE_CAMERA}); far plane 200 m. */
export function applySceneCamera(camera: THREE.PerspectiveCamera, cam: SceneDocument['camera']): void {
  const c = cam ?? DEFAULT_SCENE_CAMERA;
  camera.fov = c.fov;
  camera.far = 200;
  camera.position.set(c.position[0], c.position[1], c.position[2]);
  camera.lookAt(c.target[0], c.target[1], c.target[2]);
  camera.updateProjectionMatrix();
}

/** A box mesh of `size` centred at `at`, turned by `heading` about +Y, casting and receiving shadows. */
export function createBoxMesh(size: readonly number[], at: readonly number[], color: number, heading = 0): THREE.Mesh {
  const m = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), new THREE.MeshStandardMaterial({ color, roughness: 0.8 }));
  m.position.set(at[0], at[1], at[2]);
  m.rotation.y = heading;
  m.castShadow = true; m.receiveShadow = true;
  return m;
}

/** The environment's static boxes (obstacles), in document order. */
export function createEnvironmentMeshes(doc: SceneDocument): THREE.Mesh[] {
  return (doc.environment?.boxes ?? []).map((b) => createBoxMesh(b.size, b.center, ENVIRONMENT_COLOR));
}

/** A smart object's seats as boxes (an object without seats has one, `seatHeight` above its position). */
export function createSeatMeshes(o: SceneDocument['smartObjects'][number]): THREE.Mesh[] {
  const seats = o.seats ?? [{ offset: [0, o.seatHeight, 0], heading: 0 }];
  const c = Math.cos(o.heading), s = Math.sin(o.heading);
  return seats.map((seat) => {
    const x = o.position[0] + c * seat.offset[0] + s * seat.offset[2], z = o.position[2] - s * seat.offset[0] + c * seat.offset[2];
    return createBoxMesh(SEAT_SIZE, [x, o.position[1] + seat.offset[1] - 0.03, z], SEAT_COLOR, o.heading + seat.heading);
  });
}

function objectMesh(geometry: THREE.BufferGeometry, color: number): THREE.Mesh {
  const m = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
  m.castShadow = true;
  m.visible = false;
  return m;
}

/** A prop's mesh (hidden until placed): a small dark box, red for a ball-kind prop. */
export function createPropMesh(kind: string): THREE.Mesh {
  return objectMesh(new THREE.BoxGeometry(PROP_SIZE[0], PROP_SIZE[1], PROP_SIZE[2]), kind === 'ball' ? BALL_COLOR : PROP_COLOR);
}

/** A thrown ball's mesh (hidden until it flies). */
export function createBallMesh(radius: number): THREE.Mesh {
  return objectMesh(new THREE.SphereGeometry(radius, 16, 12), BALL_COLOR);
}

/** Takes meshes out of their parents and frees their geometries and materials. */
export function disposeMeshes(meshes: readonly THREE.Mesh[]): void {
  for (const m of meshes) {
    m.removeFromParent();
    m.geometry.dispose();
    (m.material as THREE.Material).dispose();
  }
}
