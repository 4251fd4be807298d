/**
 * The selection highlight: a ring on the ground around a selected character, and a wire box
 * around a selected smart object or prop (its pick box), both drawn over everything and
 * following the thing as it moves.
 */
import * as THREE from 'three';
import type { PickProxy } from './pick-proxies.ts';

const COLOR = 0xffb400;

/** The highlight. */
export interface SelectionMarker {
  readonly object: THREE.Object3D;
  /** Follows `proxy` (undefined: nothing selected). Allocates: no. */
  update(proxy: PickProxy | undefined): void;
  dispose(): void;
}

/** Builds the highlight. Bind-time: allocates. */
export function createSelectionMarker(): SelectionMarker {
  const object = new THREE.Group();
  object.name = 'selection-marker';
  const ringGeometry = new THREE.RingGeometry(0.36, 0.46, 40).rotateX(-Math.PI / 2);
  const ringMaterial = new THREE.MeshBasicMaterial({ color: COLOR, side: THREE.DoubleSide, depthTest: false, transparent: true, opacity: 0.9 });
  const ring = new THREE.Mesh(ringGeometry, ringMaterial);
  ring.renderOrder = 12;
  const box = new THREE.Box3();
  const boxHelper = new THREE.Box3Helper(box, COLOR);
  (boxHelper.material as THREE.LineBasicMaterial).depthTest = false;
  boxHelper.renderOrder = 12;
  object.add(ring, boxHelper);
  ring.visible = false;
  boxHelper.visible = false;
  return {
    object,
    update(proxy) {
      ring.visible = proxy !== undefined && proxy.shape === 'capsule';
      boxHelper.visible = proxy !== undefined && proxy.shape === 'box';
      if (proxy === undefined) return;
      if (proxy.shape === 'capsule') {
        ring.position.set(proxy.base.x, proxy.base.y + 0.03, proxy.base.z);
        ring.scale.setScalar(proxy.radius / 0.3);
      } else {
        box.copy(proxy.box);
      }
    },
    dispose() {
      ringGeometry.dispose(); ringMaterial.dispose();
      boxHelper.geometry.dispose(); (boxHelper.material as THREE.Material).dispose();
      object.removeFromParent();
    },
  };
}
