/**
 * Locomotion through the coordinator: a snapshot taken mid-motion and restored reproduces
 * the same poses, and messages (it accepts none) are refused with a diagnostic.
 */
import { describe, expect, test } from 'vitest';
import type { RootState } from '../../../src/core/coordinator/index.ts';
import { driveRoot, makeLocomotionCoordinator } from './graph.ts';

const DT = 1 / 60;
const rng = { next: () => 0.5 };

describe('locomotion in a coordinator', () => {
  test('restoring a snapshot taken mid-motion reproduces the same poses, frame for frame', () => {
    const c = makeLocomotionCoordinator();
    const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    let k = 0;
    const run = (n: number, record?: Float32Array[]) => {
      for (let i = 0; i < n; i++, k++) {
        driveRoot(root, k, DT);
        c.update({ dt: DT, time: k * DT, frame: k }, root, rng);
        record?.push(c.finalPose.r.slice());
      }
    };
    run(200); // walking, blending toward a run, a lock held
    const snap = c.snapshot();
    const rootAt = { position: root.position.slice(), heading: root.heading, k };
    const first: Float32Array[] = [];
    run(150, first);
    c.restore(snap);
    root.position.set(rootAt.position); root.heading = rootAt.heading; k = rootAt.k;
    const second: Float32Array[] = [];
    run(150, second);
    for (let i = 0; i < first.length; i++) expect(Array.from(second[i])).toEqual(Array.from(first[i]));
    // and the state did change over those frames (the test can fail)
    expect(Array.from(first[0])).not.toEqual(Array.from(first[149]));
  });

  test('it accepts no messages: one sent is refused with a diagnostic', () => {
    const c = makeLocomotionCoordinator();
    expect(c.send('loco', { type: 'play', data: { clip: 'walk' } })).toBe(false);
    expect(c.diagnostics().some((d) => d.code === 'choreographer/unknown-message')).toBe(true);
    expect(c.status('loco')).toBe('idle');
  });
});
