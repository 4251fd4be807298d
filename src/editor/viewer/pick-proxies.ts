/**
 * Picking on simple proxies, not on drawn triangles: a vertical capsule per character at its
 * root, a world box per smart object and prop. A ray picks the proxy it enters first. Also
 * the ray's point on a horizontal plane (dragging on the ground, a palette drop) and the
 * camera ray through a pointer position. Pure three.js math: runs in Node.
 */
import * as THREE from 'three';

/** What can be picked in the viewport (the editor's selection kinds of the same names). */
export type PickKind = 'character' | 'smartObject' | 'prop';

/** A picked thing. */
export interface PickTarget {
  readonly kind: PickKind;
  readonly id: string;
}

/** A character's proxy: a capsule standing on `base` (its root), `height` tall (metres). */
export interface CapsuleProxy {
  readonly shape: 'capsule';
  readonly target: PickTarget;
  /** The capsule's bottom centre; the owner moves it with the character. */
  readonly base: THREE.Vector3;
  height: number;
  radius: number;
}

/** An object's proxy: a world-aligned box (metres); the owner keeps it where the object is. */
export interface BoxProxy {
  readonly shape: 'box';
  readonly target: PickTarget;
  readonly box: THREE.Box3;
}

/** Either proxy. */
export type PickProxy = CapsuleProxy | BoxProxy;

/** Makes a capsule proxy (bind-time). */
export function capsuleProxy(target: PickTarget, base: ArrayLike<number>, height: number, radius: number): CapsuleProxy {
  return { shape: 'capsule', target, base: new THREE.Vector3(base[0], base[1], base[2]), height, radius };
}

/** Makes a box proxy from its corners (bind-time). */
export function boxProxy(target: PickTarget, min: ArrayLike<number>, max: ArrayLike<number>): BoxProxy {
  return { shape: 'box', target, box: new THREE.Box3(new THREE.Vector3(min[0], min[1], min[2]), new THREE.Vector3(max[0], max[1], max[2])) };
}

const _a = new THREE.Vector3();
const _b = new THREE.Vector3();
const _ba = new THREE.Vector3();
const _oa = new THREE.Vector3();
const _hit = new THREE.Vector3();
const _plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);

/** Distance along a unit-direction ray to where it enters a sphere, or -1 (behind the origin or missed). */
function raySphere(ray: THREE.Ray, centre: THREE.Vector3, radius: number): number {
  _oa.subVectors(ray.origin, centre);
  const b = _oa.dot(ray.direction), c = _oa.lengthSq() - radius * radius;
  const h = b * b - c;
  if (h < 0) return -1;
  const t = -b - Math.sqrt(h);
  return t >= 0 ? t : -1;
}

/**
 * Distance along `ray` (unit direction) to where it enters the capsule whose axis runs from
 * `base` + radius up to `base` + height - radius, or -1 when it misses. Allocates: no.
 */
export function rayCapsuleDistance(ray: THREE.Ray, base: THREE.Vector3, height: number, radius: number): number {
  const r = Math.min(radius, height / 2);
  _a.set(base.x, base.y + r, base.z);
  _b.set(base.x, base.y + height - r, base.z);
  _ba.subVectors(_b, _a);
  _oa.subVectors(ray.origin, _a);
  const baba = _ba.dot(_ba), bard = _ba.dot(ray.direction), baoa = _ba.dot(_oa);
  const rdoa = ray.direction.dot(_oa), oaoa = _oa.dot(_oa);
  let best = -1;
  // the cylinder between the caps (skipped for a ray along the axis: the caps catch it)
  const qa = baba - bard * bard;
  if (qa > 1e-12) {
    const qb = baba * rdoa - baoa * bard, qc = baba * oaoa - baoa * baoa - r * r * baba;
    const h = qb * qb - qa * qc;
    if (h >= 0) {
      const t = (-qb - Math.sqrt(h)) / qa, y = baoa + t * bard;
      if (t >= 0 && y > 0 && y < baba) best = t;
    }
  }
  const ta = raySphere(ray, _a, r), tb = raySphere(ray, _b, r);
  if (ta >= 0 && (best < 0 || ta < best)) best = ta;
  if (tb >= 0 && (best < 0 || tb < best)) best = tb;
  return best;
}

/** Distance along `ray` to where it enters `box`, or -1. Allocates: no. */
export function rayBoxDistance(ray: THREE.Ray, box: THREE.Box3): number {
  return ray.intersectBox(box, _hit) === null ? -1 : _hit.distanceTo(ray.origin);
}

/** The proxy `ray` enters first (ray direction of unit length), or null. Allocates: no. */
export function pickProxy(ray: THREE.Ray, proxies: readonly PickProxy[]): PickTarget | null {
  let best: PickTarget | null = null, bestT = Infinity;
  for (let i = 0; i < proxies.length; i++) {
    const p = proxies[i];
    const t = p.shape === 'capsule' ? rayCapsuleDistance(ray, p.base, p.height, p.radius) : rayBoxDistance(ray, p.box);
    if (t >= 0 && t < bestT) { bestT = t; best = p.target; }
  }
  return best;
}

/** Writes where `ray` meets the horizontal plane at height `y` into `out`; false when it never does (parallel, or the plane is behind). */
export function rayPlanePoint(ray: THREE.Ray, y: number, out: THREE.Vector3): boolean {
  _plane.constant = -y;
  return ray.intersectPlane(_plane, out) !== null;
}

/**
 * Sets `ray` to the camera ray through the pointer at (clientX, clientY) on an element with
 * bounds `rect` (the canvas's getBoundingClientRect). The camera's matrices must be current.
 * Allocates: no.
 */
export function cameraRayAt(camera: THREE.PerspectiveCamera, rect: { readonly left: number; readonly top: number; readonly width: number; readonly height: number }, clientX: number, clientY: number, ray: THREE.Ray): void {
  const x = ((clientX - rect.left) / rect.width) * 2 - 1, y = -((clientY - rect.top) / rect.height) * 2 + 1;
  ray.origin.setFromMatrixPosition(camera.matrixWorld);
  ray.direction.set(x, y, 0.5).unproject(camera).sub(ray.origin).normalize();
}
