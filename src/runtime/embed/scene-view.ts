/**
 * Draws a scene document's characters from the render buffer (one skeleton view each), its
 * environment boxes, smart objects (seats as boxes), props and thrown balls, from the
 * document's camera.
 * `draw` copies the newest complete frame and renders it; it allocates nothing per frame.
 */
import * as THREE from 'three';
import { skeletonForType } from '../../core/scene/index.ts';
import { compareById } from '../../core/world/index.ts';
import { createSkeletonView, createViewer, type SkeletonView, type Viewer } from '../../viewer/index.ts';
import type { SceneDocument } from '../scene/index.ts';
import { renderFloats, type RenderBuffer } from './render-buffer.ts';

/** A scene's view. */
export interface SceneView {
  readonly viewer: Viewer;
  /** Draws the newest frame; returns its number (-1: none yet). */
  draw(): number;
  dispose(): void;
}

const PALETTE = [0x4f7bd9, 0xd9734f, 0x4fae7b, 0xb04fd9, 0xd9c24f, 0x4fc2d9, 0xd94f8a, 0x7b8a4f];

/** Builds the view of `doc` on `canvas`, reading frames from `render`. Bind-time: allocates. */
export function createSceneView(canvas: HTMLCanvasElement, doc: SceneDocument, render: RenderBuffer): SceneView {
  const viewer = createViewer(canvas, { width: canvas.width, height: canvas.height });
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
  const cam = doc.camera ?? { position: [0, 10, 14] as const, target: [0, 0.8, 0] as const, fov: 45 };
  viewer.camera.fov = cam.fov;
  viewer.camera.far = 200;
  viewer.camera.position.set(cam.position[0], cam.position[1], cam.position[2]);
  viewer.camera.lookAt(cam.target[0], cam.target[1], cam.target[2]);
  viewer.camera.updateProjectionMatrix();

  const extras: THREE.Mesh[] = [];
  const box = (size: readonly number[], at: readonly number[], color: number, heading = 0) => {
    const m = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), new THREE.MeshStandardMaterial({ color, roughness: 0.8 }));
    m.position.set(at[0], at[1], at[2]);
    m.rotation.y = heading;
    m.castShadow = true; m.receiveShadow = true;
    scene.add(m);
    extras.push(m);
  };
  for (const b of doc.environment?.boxes ?? []) box(b.size, b.center, 0x8a939c);
  for (const o of doc.smartObjects) {
    const seats = o.seats ?? [{ offset: [0, o.seatHeight, 0], heading: 0 }];
    const c = Math.cos(o.heading), s = Math.sin(o.heading);
    for (const seat of seats) {
      const x = o.position[0] + c * seat.offset[0] + s * seat.offset[2], z = o.position[2] - s * seat.offset[0] + c * seat.offset[2];
      box([0.45, 0.06, 0.45], [x, o.position[1] + seat.offset[1] - 0.03, z], 0x8d6e63, o.heading + seat.heading);
    }
  }
  const types = new Map(doc.characterTypes.map((t) => [t.id, t] as const));
  const sorted = [...doc.characters].sort(compareById);
  const views: SkeletonView[] = sorted.map((c, i) => {
    const type = types.get(c.type);
    if (type === undefined) throw new Error(`[view] unknown character type "${c.type}"`);
    const v = createSkeletonView(skeletonForType(type, c.height), { color: PALETTE[i % PALETTE.length] });
    scene.add(v.object);
    return v;
  });
  // scene objects, in the render buffer's order: props (small boxes), then thrown balls
  const objects: THREE.Mesh[] = [];
  const objectMesh = (geometry: THREE.BufferGeometry, color: number): void => {
    const m = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
    m.castShadow = true;
    m.visible = false;
    scene.add(m);
    objects.push(m);
  };
  for (const p of doc.props) objectMesh(new THREE.BoxGeometry(0.07, 0.14, 0.02), p.kind === 'ball' ? 0xe0533d : 0x2d3340);
  for (const t of doc.throws) objectMesh(new THREE.SphereGeometry(t.ball.radius, 16, 12), 0xe0533d);
  const frame = new Float32Array(renderFloats(render.joints, render.objects));
  const views3 = views.map((_, i) => {
    const o = render.offset(i), j = render.joints[i];
    return { root: o, t: frame.subarray(o + 4, o + 4 + 3 * j), r: frame.subarray(o + 4 + 3 * j, o + 4 + 7 * j) };
  });
  let last = -1;
  return {
    viewer,
    draw() {
      const f = render.read(frame);
      if (f >= 0) {
        last = f;
        for (let i = 0; i < views.length; i++) {
          const v = views3[i], o = views[i].object;
          views[i].update(v.t, v.r);
          o.position.set(frame[v.root], frame[v.root + 1], frame[v.root + 2]);
          o.rotation.set(0, frame[v.root + 3], 0);
        }
        for (let i = 0, at = render.objectsOffset; i < objects.length; i++, at += 4) {
          objects[i].position.set(frame[at], frame[at + 1], frame[at + 2]);
          objects[i].visible = frame[at + 3] === 1;
        }
      }
      viewer.render();
      return last;
    },
    dispose() {
      for (const v of views) { scene.remove(v.object); v.dispose(); }
      for (const m of [...extras, ...objects]) { scene.remove(m); m.geometry.dispose(); (m.material as THREE.Material).dispose(); }
      viewer.dispose();
    },
  };
}
