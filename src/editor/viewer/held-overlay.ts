/**
 * The `held` overlay: marks what characters hold. A held thing is always drawn in the hand
 * that holds it (object-views.ts places it from the hand joint's world transform); this
 * overlay adds a wire cube around it and a line to the holding hand joint, in the holder's
 * colour, so a phone in a hand is easy to find and to tell whose it is.
 */
import * as THREE from 'three';
import { characterColor } from '../../runtime/embed/scene-props-view.ts';
import type { CharacterEntry } from './character-views.ts';
import { createFatLines } from './fat-lines.ts';
import type { ObjectViews } from './object-views.ts';
import type { Overlay } from './overlay.ts';

/** Half the side of the cube drawn around a held thing, metres. */
const HALF = 0.08;
/** The cube's 12 edges as corner index pairs (corner k: x = bit 0, y = bit 1, z = bit 2). */
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];
/** Segments per held thing: the line to the hand, then the cube. */
const SEGMENTS_EACH = 1 + EDGES.length / 2;

/** Builds the overlay over the objects' views. Bind-time: allocates. */
export function createHeldOverlay(objects: ObjectViews, characters: (id: string) => CharacterEntry | undefined): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-held';
  const small = objects.entries.filter((e) => e.isSmall).map((e) => objects.entries.indexOf(e));
  const lines = createFatLines(small.length * SEGMENTS_EACH, { width: 2, renderOrder: 11 });
  const { positions, colors } = lines;
  object.add(lines.object);
  const hand = new THREE.Vector3();
  const color = new THREE.Color();

  let v = 0;
  const vertex = (x: number, y: number, z: number): void => {
    positions[3 * v] = x; positions[3 * v + 1] = y; positions[3 * v + 2] = z;
    colors[3 * v] = color.r; colors[3 * v + 1] = color.g; colors[3 * v + 2] = color.b;
    v++;
  };
  const corner = (c: THREE.Vector3, k: number): void => {
    vertex(c.x + ((k & 1) === 1 ? HALF : -HALF), c.y + ((k & 2) === 2 ? HALF : -HALF), c.z + ((k & 4) === 4 ? HALF : -HALF));
  };

  return {
    object,
    update(frame) {
      v = 0;
      for (let i = 0; i < small.length; i++) {
        const e = objects.entries[small[i]];
        if (e.holder === null || !objects.holdingHand(small[i], hand)) continue;
        const holder = characters(e.holder);
        color.setHex(holder === undefined ? 0xffffff : characterColor(holder.index));
        const at = e.object.position;
        vertex(hand.x, hand.y, hand.z);
        vertex(at.x, at.y, at.z);
        for (let k = 0; k < EDGES.length; k++) corner(at, EDGES[k]);
      }
      lines.commit(v / 2);
      lines.setResolution(frame.width, frame.height);
    },
    dispose() {
      lines.dispose();
      object.removeFromParent();
    },
  };
}
