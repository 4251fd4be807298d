/**
 * Building a three.js bone hierarchy from a SkeletonDef (names, parents, rest translation
 * and rotation) and converting the project's ClipDefs into three.js AnimationClips
 * (QuaternionKeyframeTrack on `<bone>.quaternion`, VectorKeyframeTrack on `<bone>.position`).
 * Bind-time only: allocates.
 */
import { AnimationClip, QuaternionKeyframeTrack, VectorKeyframeTrack, type KeyframeTrack } from 'three';
import type { ClipDef } from '../../core/clip/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';

/**
 * The three.js clip for `clip` on `skeleton`: one track per channel whose joint the skeleton
 * has (by joint name, then canonical bone name), keyed at k / fps.
 */
export function toThreeClip(clip: ClipDef, skeleton: SkeletonDef): AnimationClip {
  const nf = clip.nFrames, nc = clip.joints.length;
  const times = new Float32Array(nf);
  for (let k = 0; k < nf; k++) times[k] = k / clip.fps;
  const humanoid = skeleton.humanoid as Record<string, number | undefined>;
  const tracks: KeyframeTrack[] = [];
  for (let c = 0; c < nc; c++) {
    let j = skeleton.jointNames.indexOf(clip.joints[c]);
    if (j < 0) j = humanoid[clip.joints[c]] ?? -1;
    if (j < 0) continue;
    const name = skeleton.jointNames[j];
    const q = new Float32Array(4 * nf);
    for (let k = 0; k < nf; k++) for (let i = 0; i < 4; i++) q[4 * k + i] = clip.r[(k * nc + c) * 4 + i];
    tracks.push(new QuaternionKeyframeTrack(`${name}.quaternion`, times, q));
    if (clip.t) {
      const p = new Float32Array(3 * nf);
      for (let k = 0; k < nf; k++) for (let i = 0; i < 3; i++) p[3 * k + i] = clip.t[(k * nc + c) * 3 + i];
      tracks.push(new VectorKeyframeTrack(`${name}.position`, times, p));
    }
  }
  return new AnimationClip(clip.name, nf > 1 ? (nf - 1) / clip.fps : 0, tracks);
}
