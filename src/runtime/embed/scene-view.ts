/**
 * Draws a scene document's characters from the render buffer (one skeleton view each), its
 * environment boxes, smart objects (seats as boxes), props and thrown balls, from the
 * document's camera (the pieces come from scene-props-view.ts, which the editor's viewport
 * shares). `draw` copies the newest complete frame and renders it; it allocates nothing per
 * frame.
 */
import type * as THREE from 'three';
import { skeletonForType } from '../../core/scene/index.ts';
import { compareById } from '../../core/world/index.ts';
import { createSkeletonView, createViewer, type SkeletonView, type Viewer } from '../../viewer/index.ts';
import type { SceneDocument } from '../scene/index.ts';
import { renderFloats, type RenderBuffer } from './render-buffer.ts';
import {
  applySceneCamera, applySceneLighting, characterColor, createBallMesh, createEnvironmentMeshes, createPropMesh, createSeatMeshes, disposeMeshes,
} from './scene-props-view.ts';

/** A scene's view. */
export interface SceneView {
  readonly viewer: Viewer;
  /** Draws the newest frame; returns its number (-1: none yet). */
  draw(): number;
  dispose(): void;
}

/** Builds the view of `doc` on `canvas`, reading frames from `render`. Bind-time: allocates. */
export function createSceneView(canvas: HTMLCanvasElement, doc: SceneDocument, render: RenderBuffer): SceneView {
  const viewer = createViewer(canvas, { width: canvas.width, height: canvas.height });
  const scene = viewer.scene;
  applySceneLighting(viewer);
  applySceneCamera(viewer.camera, doc.camera);

  const extras: THREE.Mesh[] = [...createEnvironmentMeshes(doc), ...doc.smartObjects.flatMap(createSeatMeshes)];
  for (const m of extras) scene.add(m);
  const types = new Map(doc.characterTypes.map((t) => [t.id, t] as const));
  const sorted = [...doc.characters].sort(compareById);
  const views: SkeletonView[] = sorted.map((c, i) => {
    const type = types.get(c.type);
    if (type === undefined) throw new Error(`[view] unknown character type "${c.type}"`);
    const v = createSkeletonView(skeletonForType(type, c.height), { color: characterColor(i) });
    scene.add(v.object);
    return v;
  });
  // scene objects, in the render buffer's order: props (small boxes), then thrown balls
  const objects: THREE.Mesh[] = [...doc.props.map((p) => createPropMesh(p.kind)), ...doc.throws.map((t) => createBallMesh(t.ball.radius))];
  for (const m of objects) scene.add(m);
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
      disposeMeshes(extras);
      disposeMeshes(objects);
      viewer.dispose();
    },
  };
}
