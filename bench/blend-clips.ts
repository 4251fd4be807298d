/**
 * The blend benchmark's motion: three base clips and one additive clip over every joint of
 * the reference humanoid (rotations on all 32 joints, hips translation too), smooth sums of
 * sines with seeded amplitudes and phases, so both sides blend the same real-looking data.
 */
import * as THREE from 'three';
import type { ClipDef } from '../src/core/clip/index.ts';
import { qFromAxisAngle, qMultiply } from '../src/core/math/index.ts';
import type { SkeletonDef } from '../src/core/skeleton/index.ts';
import { createRng } from '../src/core/world/index.ts';

const FPS = 30;
const DURATION = 2;

/** A looping clip on every joint: each joint turns about three axes by up to `amplitudeDeg`. */
export function makeBenchClip(skeleton: SkeletonDef, name: string, seed: number, amplitudeDeg: number): ClipDef {
  const rng = createRng(seed);
  const n = skeleton.parents.length;
  const nFrames = FPS * DURATION + 1;
  const r = new Float32Array(nFrames * n * 4);
  const t = new Float32Array(nFrames * n * 3);
  const coeff = Array.from({ length: n * 3 }, () => ({ a: (rng.next() * 2 - 1) * amplitudeDeg * (Math.PI / 180), phase: rng.next() * 2 * Math.PI }));
  const q = new Float64Array(8);
  for (let k = 0; k < nFrames; k++) {
    // the last sample equals the first, so the loop is seamless
    const phase = (2 * Math.PI * (k % (nFrames - 1))) / (nFrames - 1);
    for (let j = 0; j < n; j++) {
      q[0] = skeleton.restR[4 * j]; q[1] = skeleton.restR[4 * j + 1]; q[2] = skeleton.restR[4 * j + 2]; q[3] = skeleton.restR[4 * j + 3];
      for (let axis = 0; axis < 3; axis++) {
        const c = coeff[3 * j + axis];
        qFromAxisAngle(q, 4, axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0, c.a * Math.sin(phase + c.phase));
        qMultiply(q, 0, q, 0, q, 4);
      }
      r.set([q[0], q[1], q[2], q[3]], (k * n + j) * 4);
      const bob = j === 0 ? 0.03 * Math.sin(2 * phase + coeff[0].phase) : 0;
      t.set([skeleton.restT[3 * j], skeleton.restT[3 * j + 1] + bob, skeleton.restT[3 * j + 2]], (k * n + j) * 3);
    }
  }
  return { name, fps: FPS, nFrames, joints: [...skeleton.jointNames], r, t, loop: true };
}

/** The same clip as a three.js AnimationClip on bones named like the joints. */
export function toThreeClip(clip: ClipDef): THREE.AnimationClip {
  const n = clip.joints.length;
  const times = Float32Array.from({ length: clip.nFrames }, (_, k) => k / clip.fps);
  const tracks: THREE.KeyframeTrack[] = [];
  for (let c = 0; c < n; c++) {
    const q = new Float32Array(clip.nFrames * 4);
    const p = new Float32Array(clip.nFrames * 3);
    for (let k = 0; k < clip.nFrames; k++) {
      q.set(clip.r.subarray((k * n + c) * 4, (k * n + c) * 4 + 4), 4 * k);
      if (clip.t) p.set(clip.t.subarray((k * n + c) * 3, (k * n + c) * 3 + 3), 3 * k);
    }
    tracks.push(new THREE.QuaternionKeyframeTrack(`${clip.joints[c]}.quaternion`, times, q));
    tracks.push(new THREE.VectorKeyframeTrack(`${clip.joints[c]}.position`, times, p));
  }
  return new THREE.AnimationClip(clip.name, clip.nFrames > 1 ? (clip.nFrames - 1) / clip.fps : 0, tracks);
}

/** A one-frame clip of the rest pose, the reference an additive clip is made relative to. */
export function restClip(skeleton: SkeletonDef): ClipDef {
  return { name: 'rest', fps: FPS, nFrames: 1, joints: [...skeleton.jointNames], r: skeleton.restR.slice(), t: skeleton.restT.slice(), loop: false };
}
