import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { computeWorldTransforms, createReferenceHumanoid, namedMask } from '../../../src/core/skeleton/index.ts';
import { ghostJoints, ghostSegments, placeAtRoot, shadowModelTransforms } from '../../../src/editor/viewer/ghost-skeleton.ts';
import type { SceneSimulation } from '../../../src/runtime/scene/index.ts';
import { exampleScene, runScene } from './fixtures.ts';

const EPS = 1e-5;
const skeleton = createReferenceHumanoid();
const n = skeleton.parents.length;

/** The rest pose's model-space joints. */
function restModel(): Float32Array {
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, t, r);
  return t;
}

describe('ghost skeleton geometry', () => {
  it('places a model-space point at the root: turned by the heading about +Y (0 faces +Z), then moved', () => {
    const modelT = Float32Array.of(0, 1, 1); // one metre up, one ahead
    const out = new Float32Array(3);
    placeAtRoot(modelT, 0, { position: [2, 0.5, -1], heading: Math.PI / 2 }, out, 0);
    // heading pi/2 faces +X: "ahead" is +X
    expect(Math.abs(out[0] - 3)).toBeLessThan(EPS);
    expect(Math.abs(out[1] - 1.5)).toBeLessThan(EPS);
    expect(Math.abs(out[2] - -1)).toBeLessThan(EPS);
  });

  it('draws a segment for each joint whose parent is in the mask too, from the parent to the joint, in world space', () => {
    const modelT = restModel();
    const mask = namedMask(skeleton, 'leftArm');
    const root = { position: [1, 0, 4], heading: 0.7 };
    const out = new Float32Array(6 * n);
    const count = ghostSegments(skeleton, mask, modelT, root, out);
    const expected: [number, number][] = [];
    for (let j = 0; j < n; j++) { const p = skeleton.parents[j]; if (p >= 0 && mask[j] === 1 && mask[p] === 1) expected.push([p, j]); }
    expect(count).toBe(expected.length);
    expect(count).toBeGreaterThan(2);
    const want = new Float32Array(3);
    expected.forEach(([p, j], k) => {
      placeAtRoot(modelT, p, root, want, 0);
      for (let a = 0; a < 3; a++) expect(Math.abs(out[6 * k + a] - want[a])).toBeLessThan(EPS);
      placeAtRoot(modelT, j, root, want, 0);
      for (let a = 0; a < 3; a++) expect(Math.abs(out[6 * k + 3 + a] - want[a])).toBeLessThan(EPS);
    });
    // bone lengths survive the placement
    const [p, j] = expected[0];
    const rest = Math.hypot(modelT[3 * j] - modelT[3 * p], modelT[3 * j + 1] - modelT[3 * p + 1], modelT[3 * j + 2] - modelT[3 * p + 2]);
    expect(Math.abs(Math.hypot(out[3] - out[0], out[4] - out[1], out[5] - out[2]) - rest)).toBeLessThan(EPS);
  });

  it('draws a point at every masked joint and nothing for the others', () => {
    const mask = namedMask(skeleton, 'head');
    const out = new Float32Array(3 * n).fill(NaN);
    const count = ghostJoints(mask, restModel(), { position: [0, 0, 0], heading: 0 }, out);
    expect(count).toBe(mask.reduce((a, b) => a + b, 0));
    expect(Number.isNaN(out[3 * count])).toBe(true);
  });

  describe('from a real shadow', () => {
    let sim: SceneSimulation;
    beforeAll(async () => { sim = (await runScene(exampleScene('conversation'))).sim; sim.step(30); });
    afterAll(() => sim.dispose());

    it('the locomotion ghost stands where the character stands, its hips over the root', () => {
      const ann = sim.world.character('ann')!;
      const shadow = ann.coordinator.shadowOf('locomotion')!;
      const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
      shadowModelTransforms(ann.skeleton, shadow.pose, t, r);
      const joints = new Float32Array(3 * n);
      const count = ghostJoints(shadow.mask, t, ann.root, joints);
      expect(count).toBe(shadow.mask.reduce((a, b) => a + b, 0));
      const hips = ann.skeleton.humanoid.hips!;
      const at = new Float32Array(3);
      placeAtRoot(t, hips, ann.root, at, 0);
      expect(Math.hypot(at[0] - ann.root.position[0], at[2] - ann.root.position[2])).toBeLessThan(0.15);
      expect(at[1]).toBeGreaterThan(0.7);
      // the gesture's shadow is an upper body: fewer joints, no legs
      const gesture = ann.coordinator.shadowOf('gesture')!;
      expect(gesture.mask[ann.skeleton.humanoid.leftUpperLeg!]).toBe(0);
      expect(ghostSegments(ann.skeleton, gesture.mask, t, ann.root, new Float32Array(6 * n))).toBeLessThan(ghostSegments(ann.skeleton, shadow.mask, t, ann.root, new Float32Array(6 * n)));
    });
  });
});
