/**
 * The `paths` overlay: each walking agent's path ahead as a polyline (from where it is
 * through the corners it has yet to reach) and its target as a ring on the ground, in its
 * character's colour. One line object and one instanced ring for all agents, sized once.
 */
import * as THREE from 'three';
import type { SceneNavigation } from '../../core/nav/index.ts';
import { characterColor } from '../../runtime/embed/scene-props-view.ts';
import { agentPathPoints, agentTarget } from './agent-path.ts';
import type { CharacterEntry } from './character-views.ts';
import { createFatLines } from './fat-lines.ts';
import type { Overlay } from './overlay.ts';

/** Metres above the ground the lines run, so they stay over the navmesh overlay. */
const LIFT = 0.05;
/** Path width, CSS pixels. */
const LINE_WIDTH = 3;

/** Builds the overlay for the characters' agents. Bind-time: allocates. */
export function createPathsOverlay(navigation: SceneNavigation | undefined, characters: readonly CharacterEntry[]): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-paths';
  const walkers = characters
    .map((e) => ({ agent: navigation?.agentOf(e.id) ?? -1, color: new THREE.Color(characterColor(e.index)) }))
    .filter((w) => w.agent >= 0);
  const maxCorners = navigation?.layer?.agents.maxCorners ?? 1;
  const maxSegments = Math.max(1, walkers.length * maxCorners);
  const lines = createFatLines(maxSegments, { width: LINE_WIDTH, renderOrder: 9 });
  const { positions, colors } = lines;
  const path = new Float32Array(3 * (maxCorners + 1));
  const ringGeometry = new THREE.RingGeometry(0.14, 0.22, 24).rotateX(-Math.PI / 2);
  const ringMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide, depthTest: false, transparent: true });
  const rings = new THREE.InstancedMesh(ringGeometry, ringMaterial, Math.max(1, walkers.length));
  rings.frustumCulled = false;
  rings.renderOrder = 9;
  rings.count = 0;
  rings.setColorAt(0, new THREE.Color(0xffffff));
  object.add(lines.object, rings);
  const target = new Float32Array(3);
  const m = new THREE.Matrix4();

  return {
    object,
    update(frame) {
      const layer = navigation?.layer; // read each frame: a rebuild may make a new layer
      if (layer === undefined) return;
      const agents = layer.agents;
      let nSeg = 0, nRing = 0;
      for (let w = 0; w < walkers.length; w++) {
        const { agent, color } = walkers[w];
        const n = agentPathPoints(agents, agent, path);
        for (let k = 0; k + 1 < n; k++, nSeg++) {
          const o = 6 * nSeg;
          for (let e = 0; e < 2; e++) {
            const q = 3 * (k + e), v = o + 3 * e;
            positions[v] = path[q]; positions[v + 1] = path[q + 1] + LIFT; positions[v + 2] = path[q + 2];
            colors[v] = color.r; colors[v + 1] = color.g; colors[v + 2] = color.b;
          }
        }
        if (agentTarget(agents, agent, target)) {
          m.makeTranslation(target[0], target[1] + LIFT, target[2]);
          rings.setMatrixAt(nRing, m);
          rings.setColorAt(nRing, color);
          nRing++;
        }
      }
      lines.commit(nSeg);
      lines.setResolution(frame.width, frame.height);
      rings.count = nRing;
      rings.instanceMatrix.needsUpdate = true;
      if (rings.instanceColor) rings.instanceColor.needsUpdate = true;
    },
    dispose() {
      lines.dispose();
      rings.dispose(); ringGeometry.dispose(); ringMaterial.dispose();
      object.removeFromParent();
    },
  };
}
