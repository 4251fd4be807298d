/**
 * The `navmesh` overlay: the navigator's walkable triangles (its debugMesh) as a translucent
 * mesh with their edges, a little above the ground. Built the first time it is shown and
 * again after navigation rebuilt the navmesh (a new build's stats object).
 */
import * as THREE from 'three';
import type { SceneNavigation } from '../../core/nav/index.ts';
import type { Overlay } from './overlay.ts';

const FILL_COLOR = 0x1fa88a;
const EDGE_COLOR = 0x0b5e4d;
/** Metres above the walkable surface, so the overlay never z-fights with the ground. */
const LIFT = 0.025;

/** Builds the overlay over a scene's navigation (none: the overlay stays empty). Bind-time: allocates. */
export function createNavmeshOverlay(navigation: SceneNavigation | undefined): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-navmesh';
  object.position.y = LIFT;
  const fill = new THREE.MeshBasicMaterial({ color: FILL_COLOR, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide });
  const edge = new THREE.LineBasicMaterial({ color: EDGE_COLOR, transparent: true, opacity: 0.8 });
  let built: object | null | undefined;
  let mesh: THREE.Mesh | undefined, edges: THREE.LineSegments | undefined;

  const clear = (): void => {
    if (mesh) { mesh.removeFromParent(); mesh.geometry.dispose(); mesh = undefined; }
    if (edges) { edges.removeFromParent(); edges.geometry.dispose(); edges = undefined; }
  };
  /** Reads the triangles again (when navigation's build changed). Allocates. */
  const build = (): void => {
    clear();
    built = navigation?.buildStats ?? null;
    const navigator = navigation?.navigator;
    if (navigator === undefined || !navigator.isReady) return;
    const debug = navigator.debugMesh();
    if (debug.indices.length === 0) return;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(debug.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(debug.indices, 1));
    mesh = new THREE.Mesh(geometry, fill);
    edges = new THREE.LineSegments(new THREE.WireframeGeometry(geometry), edge);
    object.add(mesh, edges);
  };

  return {
    object,
    update() {
      if (built !== (navigation?.buildStats ?? null) || built === undefined) build();
    },
    dispose() {
      clear();
      fill.dispose(); edge.dispose();
      object.removeFromParent();
    },
  };
}
