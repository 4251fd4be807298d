/**
 * The `contributions` overlay: the selected character's final skeleton with each bone
 * coloured by the choreographer that has the largest share of it at the output (the
 * coordinator's provenance shares, idle transformers seen through as contributions.ts
 * explains; grey where nobody owns the joint). A bone is the segment
 * from a joint to its child, which that joint's rotation turns, so a segment takes its
 * parent joint's colour and each joint sphere its own. The sticks are a little wider than
 * the mannequin's limbs, so they cover it. The inspector's numbers come from
 * contributionRows (contributions.ts).
 */
import * as THREE from 'three';
import { computeBoneRadii } from '../../viewer/index.ts';
import type { CharacterEntry } from './character-views.ts';
import { choreographerColor, UNOWNED_COLOR } from './choreographer-colors.ts';
import { bindShares, dominantChoreographer, refreshIdle, type BoundShares } from './contributions.ts';
import type { Overlay, OverlayFrame } from './overlay.ts';

/** How much wider than the mannequin's limbs the sticks are. */
const OVERSIZE = 1.2;
/** Thinnest stick, metres (finger bones stay visible). */
const MIN_RADIUS = 0.008;

interface Bound {
  readonly entry: CharacterEntry;
  readonly coordinator: CharacterEntry['character']['coordinator'];
  readonly shares: BoundShares;
  readonly colors: readonly THREE.Color[];
  readonly limbJoints: Int16Array;
  readonly limbRadius: Float32Array;
  readonly sphereRadius: Float32Array;
  readonly limbs: THREE.InstancedMesh;
  readonly spheres: THREE.InstancedMesh;
}

const _m = new THREE.Matrix4();
const _p = new THREE.Vector3();
const _d = new THREE.Vector3();
const _s = new THREE.Vector3();
const _q = new THREE.Quaternion();
const _up = new THREE.Vector3(0, 1, 0);
const _identity = new THREE.Quaternion();
const _unowned = new THREE.Color(UNOWNED_COLOR);

/** Builds the overlay (it binds to a character when one is selected). Bind-time: allocates. */
export function createContributionsOverlay(): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-contributions';
  const limbGeometry = new THREE.CylinderGeometry(1, 1, 1, 8, 1, false).translate(0, 0.5, 0);
  const sphereGeometry = new THREE.SphereGeometry(1, 10, 8);
  const material = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.7 });
  let bound: Bound | undefined;

  const unbind = (): void => {
    if (bound === undefined) return;
    bound.limbs.removeFromParent(); bound.spheres.removeFromParent();
    bound.limbs.dispose(); bound.spheres.dispose();
    bound = undefined;
  };
  /** Binds to a character (on selection, or after its coordinator changed). Allocates. */
  const bind = (entry: CharacterEntry): Bound => {
    unbind();
    const skeleton = entry.character.skeleton, n = skeleton.parents.length;
    const radii = computeBoneRadii(skeleton);
    const limbList: number[] = [];
    for (let j = 0; j < n; j++) if (skeleton.parents[j] >= 0 && radii.segment[j] > 0) limbList.push(j);
    const limbJoints = Int16Array.from(limbList);
    const limbs = new THREE.InstancedMesh(limbGeometry, material, Math.max(1, limbJoints.length));
    limbs.count = limbJoints.length;
    const spheres = new THREE.InstancedMesh(sphereGeometry, material, Math.max(1, n));
    for (const m of [limbs, spheres]) { m.frustumCulled = false; m.setColorAt(0, _unowned); object.add(m); }
    const shares = bindShares(entry.character.coordinator);
    bound = {
      entry, coordinator: entry.character.coordinator, shares,
      colors: shares.ids.map((id) => new THREE.Color(choreographerColor(id))),
      limbJoints,
      limbRadius: Float32Array.from(limbJoints, (j) => Math.max(MIN_RADIUS, radii.segment[j] * OVERSIZE)),
      sphereRadius: Float32Array.from(radii.joint, (r) => (r > 0 ? Math.max(MIN_RADIUS, r * OVERSIZE) : 0)),
      limbs, spheres,
    };
    return bound;
  };
  const colorOf = (b: Bound, j: number): THREE.Color => {
    const c = dominantChoreographer(b.shares, j);
    return c < 0 ? _unowned : b.colors[c];
  };
  const draw = (b: Bound): void => {
    const ch = b.entry.character, parents = ch.skeleton.parents, t = ch.worldT;
    refreshIdle(b.shares, ch.coordinator);
    object.position.copy(b.entry.view.object.position);
    object.rotation.copy(b.entry.view.object.rotation);
    for (let i = 0; i < b.limbJoints.length; i++) {
      const j = b.limbJoints[i], p = parents[j];
      const dx = t[3 * j] - t[3 * p], dy = t[3 * j + 1] - t[3 * p + 1], dz = t[3 * j + 2] - t[3 * p + 2];
      const len = Math.sqrt(dx * dx + dy * dy + dz * dz); // a local: no boxed double from a call
      _p.fromArray(t, 3 * p);
      if (len > 1e-6) _d.set(dx / len, dy / len, dz / len); else _d.copy(_up);
      _q.setFromUnitVectors(_up, _d);
      const r = b.limbRadius[i];
      _s.set(r, len, r);
      _m.compose(_p, _q, _s);
      b.limbs.setMatrixAt(i, _m);
      b.limbs.setColorAt(i, colorOf(b, p));
    }
    let k = 0;
    for (let j = 0; j < parents.length; j++) {
      const r = b.sphereRadius[j];
      if (r <= 0) continue;
      _p.fromArray(t, 3 * j);
      _s.set(r, r, r);
      _m.compose(_p, _identity, _s);
      b.spheres.setMatrixAt(k, _m);
      b.spheres.setColorAt(k, colorOf(b, j));
      k++;
    }
    b.spheres.count = k;
    b.limbs.instanceMatrix.needsUpdate = true;
    b.spheres.instanceMatrix.needsUpdate = true;
    if (b.limbs.instanceColor) b.limbs.instanceColor.needsUpdate = true;
    if (b.spheres.instanceColor) b.spheres.instanceColor.needsUpdate = true;
  };

  return {
    object,
    update(frame: OverlayFrame) {
      const entry = frame.selected;
      if (entry === undefined) { unbind(); return; }
      const b = bound !== undefined && bound.entry === entry && bound.coordinator === entry.character.coordinator ? bound : bind(entry);
      draw(b);
    },
    hide: unbind,
    dispose() {
      unbind();
      limbGeometry.dispose(); sphereGeometry.dispose(); material.dispose();
      object.removeFromParent();
    },
  };
}
