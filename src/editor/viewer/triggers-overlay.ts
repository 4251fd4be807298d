/**
 * The `triggers` overlay: the document's trigger regions as wireframe boxes (a region
 * trigger's x/z rectangle, REGION_HEIGHT tall), and each proximity trigger as a ring of its
 * distance around its first actor, which follows that actor. Time and message triggers have
 * no place and are not drawn.
 */
import * as THREE from 'three';
import type { SceneDocument } from '../../runtime/scene/index.ts';
import type { CharacterEntry } from './character-views.ts';
import type { Overlay } from './overlay.ts';

/** How tall a region's box is drawn, metres. */
export const REGION_HEIGHT = 2;
const REGION_COLOR = 0xe8710a;
const PROXIMITY_COLOR = 0xc2410c;
const RING_SEGMENTS = 64;

/** A region trigger's box: centre and size (metres) from its x/z corners. */
export function regionBox(min: readonly number[], max: readonly number[]): { readonly center: [number, number, number]; readonly size: [number, number, number] } {
  return {
    center: [(min[0] + max[0]) / 2, REGION_HEIGHT / 2, (min[1] + max[1]) / 2],
    size: [Math.abs(max[0] - min[0]), REGION_HEIGHT, Math.abs(max[1] - min[1])],
  };
}

/** Builds the overlay for the document's triggers. Bind-time: allocates. */
export function createTriggersOverlay(doc: SceneDocument, characters: (id: string) => CharacterEntry | undefined): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-triggers';
  const regionMaterial = new THREE.LineBasicMaterial({ color: REGION_COLOR });
  const ringMaterial = new THREE.LineBasicMaterial({ color: PROXIMITY_COLOR, transparent: true, opacity: 0.8 });
  const geometries: THREE.BufferGeometry[] = [];
  const rings: { readonly line: THREE.LineLoop; readonly entry: CharacterEntry }[] = [];
  for (const t of doc.triggers) {
    if (t.kind === 'region') {
      const { center, size } = regionBox(t.min, t.max);
      const box = new THREE.BoxGeometry(size[0], size[1], size[2]);
      const g = new THREE.EdgesGeometry(box);
      box.dispose();
      geometries.push(g);
      const lines = new THREE.LineSegments(g, regionMaterial);
      lines.name = `trigger-${t.id}`;
      lines.position.set(center[0], center[1], center[2]);
      object.add(lines);
    } else if (t.kind === 'proximity') {
      const entry = characters(t.a);
      if (entry === undefined) continue;
      const points = new Float32Array(3 * RING_SEGMENTS);
      for (let k = 0; k < RING_SEGMENTS; k++) {
        const a = (2 * Math.PI * k) / RING_SEGMENTS;
        points[3 * k] = t.distance * Math.cos(a); points[3 * k + 1] = 0.04; points[3 * k + 2] = t.distance * Math.sin(a);
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(points, 3));
      geometries.push(g);
      const line = new THREE.LineLoop(g, ringMaterial);
      line.name = `trigger-${t.id}`;
      object.add(line);
      rings.push({ line, entry });
    }
  }

  return {
    object,
    update() {
      for (let i = 0; i < rings.length; i++) {
        const p = rings[i].entry.view.object.position;
        rings[i].line.position.set(p.x, p.y, p.z);
      }
    },
    dispose() {
      for (const g of geometries) g.dispose();
      regionMaterial.dispose(); ringMaterial.dispose();
      object.removeFromParent();
    },
  };
}
