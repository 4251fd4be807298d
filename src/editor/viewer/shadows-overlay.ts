/**
 * The `shadows` overlay: each choreographer's shadow as a coloured ghost skeleton (the
 * paper's Figure 2), a line skeleton over the shadow's own joints with a dot per joint, one
 * colour per choreographer id, drawn at the character's root over the mannequins. Shown for
 * the selected character, or for every character when none is selected. A choreographer
 * that level of detail bypasses is hidden (it is not updated, so its shadow is stale), and
 * so is an idle transformer (its shadow is a copy of its input: the default type's ragdoll
 * would draw the whole final pose over every character in its grey). A
 * character whose coordinator was replaced (a pose graph edit) is bound again on the next
 * update.
 */
import * as THREE from 'three';
import type { Coordinator } from '../../core/coordinator/index.ts';
import type { CharacterEntry } from './character-views.ts';
import { choreographerColor } from './choreographer-colors.ts';
import { createFatLines, type FatLines } from './fat-lines.ts';
import { ghostJoints, ghostSegments, shadowModelTransforms, type LocalPose } from './ghost-skeleton.ts';
import type { Overlay, OverlayFrame } from './overlay.ts';

/** Drawn above everything else, so a ghost inside a mannequin still shows. */
const RENDER_ORDER = 10;
/** Ghost bone width and joint dot size, CSS pixels. */
const LINE_WIDTH = 2;
const DOT_SIZE = 4;
/** See-through, so the mannequin under a ghost (often in the same pose) still shows. */
const OPACITY = 0.6;

interface Ghost {
  readonly id: string;
  readonly pose: LocalPose;
  readonly mask: Uint8Array;
  readonly isTransformer: boolean;
  readonly lines: FatLines;
  readonly points: THREE.Points;
  readonly group: THREE.Group;
}

interface CharacterGhosts {
  readonly entry: CharacterEntry;
  readonly group: THREE.Group;
  coordinator: Coordinator | undefined;
  ghosts: Ghost[];
  readonly modelT: Float32Array;
  readonly modelR: Float32Array;
}

/** Builds the overlay for `characters`. Bind-time: allocates. */
export function createShadowsOverlay(characters: readonly CharacterEntry[]): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-shadows';
  const dotMaterials = new Map<string, THREE.PointsMaterial>();
  const dotMaterial = (id: string): THREE.PointsMaterial => {
    let m = dotMaterials.get(id);
    if (m === undefined) {
      m = new THREE.PointsMaterial({ color: choreographerColor(id), size: DOT_SIZE, sizeAttenuation: false, depthTest: false, depthWrite: false, transparent: true, opacity: OPACITY });
      dotMaterials.set(id, m);
    }
    return m;
  };
  const disposeGhosts = (c: CharacterGhosts): void => {
    for (const g of c.ghosts) { g.group.removeFromParent(); g.lines.dispose(); g.points.geometry.dispose(); }
    c.ghosts = [];
  };
  /** Looks up the coordinator's shadows (again after a pose graph edit). Bind-time: allocates. */
  const bind = (c: CharacterGhosts): void => {
    disposeGhosts(c);
    const coordinator = c.entry.character.coordinator;
    c.coordinator = coordinator;
    const n = c.entry.character.skeleton.parents.length;
    const transformers = new Set(coordinator.plan.choreographers.filter((p) => p.kind === 'transformer').map((p) => p.nodeId));
    for (const id of coordinator.choreographerIds()) {
      const shadow = coordinator.shadowOf(id);
      if (shadow === undefined) continue;
      const lines = createFatLines(n, { width: LINE_WIDTH, color: choreographerColor(id), opacity: OPACITY, renderOrder: RENDER_ORDER });
      const pointGeometry = new THREE.BufferGeometry();
      pointGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
      const points = new THREE.Points(pointGeometry, dotMaterial(id));
      points.frustumCulled = false;
      points.renderOrder = RENDER_ORDER;
      const group = new THREE.Group();
      group.name = `ghost-${id}`;
      group.add(lines.object, points);
      c.group.add(group);
      c.ghosts.push({ id, pose: shadow.pose, mask: shadow.mask, isTransformer: transformers.has(id), lines, points, group });
    }
  };
  const all: CharacterGhosts[] = characters.map((entry) => {
    const n = entry.character.skeleton.parents.length;
    const group = new THREE.Group();
    group.name = `ghosts-${entry.id}`;
    object.add(group);
    return { entry, group, coordinator: undefined, ghosts: [], modelT: new Float32Array(3 * n), modelR: new Float32Array(4 * n) };
  });

  const drawGhost = (c: CharacterGhosts, g: Ghost, frame: OverlayFrame): void => {
    const ch = c.entry.character;
    const co = ch.coordinator;
    g.group.visible = !co.isBypassed(g.id) && !(g.isTransformer && co.isPassive(g.id));
    if (!g.group.visible) return;
    shadowModelTransforms(ch.skeleton, g.pose, c.modelT, c.modelR);
    g.lines.commit(ghostSegments(ch.skeleton, g.mask, c.modelT, ch.root, g.lines.positions));
    g.lines.setResolution(frame.width, frame.height);
    const pointAttr = g.points.geometry.getAttribute('position') as THREE.BufferAttribute;
    g.points.geometry.setDrawRange(0, ghostJoints(g.mask, c.modelT, ch.root, pointAttr.array as Float32Array));
    pointAttr.needsUpdate = true;
  };

  return {
    object,
    update(frame) {
      const only = frame.selected;
      for (let i = 0; i < all.length; i++) {
        const c = all[i];
        const shown = only === undefined || only === c.entry;
        c.group.visible = shown;
        if (!shown) continue;
        if (c.coordinator !== c.entry.character.coordinator) bind(c);
        for (let k = 0; k < c.ghosts.length; k++) drawGhost(c, c.ghosts[k], frame);
      }
    },
    dispose() {
      for (const c of all) disposeGhosts(c);
      for (const m of dotMaterials.values()) m.dispose();
      object.removeFromParent();
    },
  };
}
