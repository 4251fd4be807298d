import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { boxProxy, cameraRayAt, capsuleProxy, pickProxy, rayBoxDistance, rayCapsuleDistance, rayPlanePoint } from '../../../src/editor/viewer/pick-proxies.ts';

const EPS = 1e-6;
const rayFrom = (o: number[], d: number[]) => new THREE.Ray(new THREE.Vector3(...o), new THREE.Vector3(...d).normalize());

describe('picking on proxies', () => {
  const ann = capsuleProxy({ kind: 'character', id: 'ann' }, [0, 0, 0], 1.8, 0.3);
  const bob = capsuleProxy({ kind: 'character', id: 'bob' }, [0, 0, -3], 1.8, 0.3);
  const chair = boxProxy({ kind: 'smartObject', id: 'chair' }, [2, 0, -0.25], [2.5, 0.5, 0.25]);

  it('a ray through a character capsule picks it, entering at the capsule surface', () => {
    const ray = rayFrom([0, 1, 5], [0, 0, -1]);
    expect(pickProxy(ray, [ann, chair])).toEqual({ kind: 'character', id: 'ann' });
    expect(Math.abs(rayCapsuleDistance(ray, ann.base, ann.height, ann.radius) - 4.7)).toBeLessThan(EPS);
  });

  it('the nearest proxy along the ray wins', () => {
    expect(pickProxy(rayFrom([0, 1, 5], [0, 0, -1]), [bob, ann])?.id).toBe('ann');
    expect(pickProxy(rayFrom([0, 1, -8], [0, 0, 1]), [ann, bob])?.id).toBe('bob');
  });

  it('a ray that passes beside, above or behind misses', () => {
    expect(pickProxy(rayFrom([0.31, 1, 5], [0, 0, -1]), [ann])).toBeNull();
    expect(pickProxy(rayFrom([0, 1.85, 5], [0, 0, -1]), [ann])).toBeNull();
    expect(pickProxy(rayFrom([0, 1, 5], [0, 0, 1]), [ann])).toBeNull();
  });

  it('the rounded caps count: a ray straight down the axis hits the top of the head', () => {
    const down = rayFrom([0, 10, 0], [0, -1, 0]);
    expect(Math.abs(rayCapsuleDistance(down, ann.base, ann.height, ann.radius) - 8.2)).toBeLessThan(EPS);
    // a ray grazing the top cap's corner misses where a cylinder's would hit
    expect(rayCapsuleDistance(rayFrom([0.29, 1.78, 5], [0, 0, -1]), ann.base, ann.height, ann.radius)).toBe(-1);
  });

  it('a ray into an object box picks the object', () => {
    const ray = rayFrom([2.25, 3, 0], [0, -1, 0]);
    expect(pickProxy(ray, [ann, chair])).toEqual({ kind: 'smartObject', id: 'chair' });
    expect(Math.abs(rayBoxDistance(ray, chair.box) - 2.5)).toBeLessThan(EPS);
  });

  it('finds where a ray meets the ground, and not when it points away from it', () => {
    const out = new THREE.Vector3();
    expect(rayPlanePoint(rayFrom([0, 2, 0], [1, -1, 0]), 0, out)).toBe(true);
    expect(out.distanceTo(new THREE.Vector3(2, 0, 0))).toBeLessThan(EPS);
    expect(rayPlanePoint(rayFrom([0, 2, 0], [1, -1, 0]), 0.5, out)).toBe(true);
    expect(out.x).toBeCloseTo(1.5, 9);
    expect(rayPlanePoint(rayFrom([0, 2, 0], [1, 1, 0]), 0, out)).toBe(false);
  });

  it('the camera ray through the canvas centre goes where the camera looks', () => {
    const camera = new THREE.PerspectiveCamera(45, 4 / 3, 0.1, 100);
    camera.position.set(0, 10, 14);
    camera.lookAt(0, 0.8, 0);
    camera.updateMatrixWorld();
    const ray = new THREE.Ray();
    cameraRayAt(camera, { left: 10, top: 20, width: 400, height: 300 }, 210, 170, ray);
    const look = new THREE.Vector3(0, 0.8, 0).sub(camera.position).normalize();
    expect(ray.direction.angleTo(look)).toBeLessThan(1e-4);
    // a pointer left of centre looks left
    cameraRayAt(camera, { left: 10, top: 20, width: 400, height: 300 }, 60, 170, ray);
    expect(ray.direction.x).toBeLessThan(0);
  });
});
