/**
 * The simulation's characters drawn straight from the world (the editor runs the scene in
 * the page's thread, so there is no render buffer): one mannequin per world character, in
 * id order, placed at its root and posed from its model-space transforms, and a pick capsule
 * that follows it. A character being dragged is drawn where the pointer has it.
 */
import type * as THREE from 'three';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';
import type { WorldCharacter } from '../../core/world/index.ts';
import { characterColor } from '../../runtime/embed/scene-props-view.ts';
import { createSkeletonView, type SkeletonView } from '../../viewer/index.ts';
import { capsuleProxy, type CapsuleProxy } from './pick-proxies.ts';

/** Radius of a character's pick capsule, metres. */
export const CHARACTER_PICK_RADIUS = 0.3;
/** Head room above the highest rest joint (the top of the head), metres. */
const HEAD_ROOM = 0.14;

/** One drawn character. */
export interface CharacterEntry {
  readonly id: string;
  /** Index in id order (its colour, its place in the world's list). */
  readonly index: number;
  readonly character: WorldCharacter;
  readonly view: SkeletonView;
  readonly proxy: CapsuleProxy;
  /** Standing height, metres (the capsule's). */
  readonly height: number;
}

/** The characters' views. */
export interface CharacterViews {
  readonly entries: readonly CharacterEntry[];
  byId(id: string): CharacterEntry | undefined;
  /** Draws character `index` at (x, z) instead of its root until cleared with index -1. */
  setDragged(index: number, x: number, z: number): void;
  /** Poses and places every character, and moves the capsules along. Allocates: no. */
  update(): void;
  dispose(): void;
}

/** The top of a skeleton standing in its rest pose, metres. Bind-time: allocates. */
export function standingHeight(skeleton: SkeletonDef): number {
  const n = skeleton.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, t, r);
  let top = 0;
  for (let j = 0; j < n; j++) if (t[3 * j + 1] > top) top = t[3 * j + 1];
  return top + HEAD_ROOM;
}

/** Builds the views of `characters` (the world's, in id order) under `parent`. Bind-time: allocates. */
export function createCharacterViews(characters: readonly WorldCharacter[], parent: THREE.Object3D): CharacterViews {
  const entries: CharacterEntry[] = characters.map((character, index) => {
    const view = createSkeletonView(character.skeleton, { color: characterColor(index) });
    parent.add(view.object);
    const height = standingHeight(character.skeleton);
    const proxy = capsuleProxy({ kind: 'character', id: character.id }, character.root.position, height, CHARACTER_PICK_RADIUS);
    return { id: character.id, index, character, view, proxy, height };
  });
  const byId = new Map(entries.map((e) => [e.id, e] as const));
  let dragged = -1, dragX = 0, dragZ = 0;
  return {
    entries,
    byId: (id) => byId.get(id),
    setDragged(index, x, z) { dragged = index; dragX = x; dragZ = z; },
    update() {
      for (let i = 0; i < entries.length; i++) {
        const e = entries[i], c = e.character, p = c.root.position, o = e.view.object;
        e.view.update(c.worldT, c.worldR);
        if (i === dragged) o.position.set(dragX, p[1], dragZ);
        else o.position.set(p[0], p[1], p[2]);
        o.rotation.set(0, c.root.heading, 0);
        e.proxy.base.copy(o.position);
      }
    },
    dispose() {
      for (const e of entries) { e.view.object.removeFromParent(); e.view.dispose(); }
    },
  };
}
