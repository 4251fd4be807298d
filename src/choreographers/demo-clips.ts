/**
 * Small procedural clips for the demo page and tests until the asset pipeline brings the
 * built-in humanoid's authored clips: an idle with breathing and weight shift, and a wave.
 * Both are written on the canonical bone names of a T-pose skeleton facing +Z.
 */
import type { ClipDef } from '../core/clip/index.ts';
import { qFromAxisAngle, qMultiply } from '../core/math/index.ts';
import { createReferenceHumanoid, type HumanoidBoneName, type SkeletonDef } from '../core/skeleton/index.ts';

const DEG = Math.PI / 180;

/** Rotation of each channel at time t: axis-angle pairs composed left to right. */
type ChannelFn = (t: number) => readonly (readonly [number, number, number, number])[];

/**
 * Samples the channel functions into a clip. With `hips`, the clip carries translations:
 * the hips take hips(t), every other channel keeps its rest offset from `skeleton`.
 */
function buildClip(
  name: string, duration: number, fps: number, loop: boolean, channels: Record<string, ChannelFn>,
  hips?: { skeleton: SkeletonDef; at: (t: number) => readonly [number, number, number] },
): ClipDef {
  const joints = Object.keys(channels);
  const nFrames = Math.round(duration * fps) + 1;
  const r = new Float32Array(nFrames * joints.length * 4);
  const t = hips ? new Float32Array(nFrames * joints.length * 3) : undefined;
  const rest = hips ? joints.map((joint) => {
    const j = hips.skeleton.humanoid[joint as HumanoidBoneName] ?? -1;
    if (j < 0) throw new Error(`[demo] the skeleton has no joint "${joint}"`);
    return Array.from(hips.skeleton.restT.subarray(3 * j, 3 * j + 3));
  }) : [];
  const q = new Float64Array(8);
  for (let k = 0; k < nFrames; k++) {
    const time = k / fps;
    joints.forEach((joint, c) => {
      q[0] = 0; q[1] = 0; q[2] = 0; q[3] = 1;
      for (const [x, y, z, angle] of channels[joint](time)) {
        qFromAxisAngle(q, 4, x, y, z, angle);
        qMultiply(q, 0, q, 0, q, 4);
      }
      r.set([q[0], q[1], q[2], q[3]], (k * joints.length + c) * 4);
      if (t && hips) t.set(joint === 'hips' ? hips.at(time) : rest[c], (k * joints.length + c) * 3);
    });
  }
  return { name, fps, nFrames, joints, r, t, loop };
}

/** The demo idle: arms down, breathing in the chest, a slow weight shift in the hips (4 s loop). */
export function createDemoIdleClip(height = 1.75): ClipDef {
  const w = (2 * Math.PI) / 4;
  const s = height / 1.75;
  const hips = 0.99 * s;
  const channels: Record<string, ChannelFn> = {
    hips: (t) => [[0, 0, 1, 2 * DEG * Math.sin(w * t)]],
    spine: (t) => [[0, 0, 1, -1.5 * DEG * Math.sin(w * t)]],
    chest: (t) => [[1, 0, 0, -1.5 * DEG * Math.sin(2 * w * t)]],
    neck: (t) => [[1, 0, 0, 1 * DEG * Math.sin(2 * w * t + 1)]],
    leftUpperArm: (t) => [[0, 0, 1, -72 * DEG + 1.5 * DEG * Math.sin(2 * w * t)]],
    rightUpperArm: (t) => [[0, 0, 1, 72 * DEG - 1.5 * DEG * Math.sin(2 * w * t)]],
    leftLowerArm: () => [[0, 1, 0, 12 * DEG]],
    rightLowerArm: () => [[0, 1, 0, -12 * DEG]],
    leftUpperLeg: (t) => [[0, 0, 1, -2 * DEG * Math.sin(w * t)]],
    rightUpperLeg: (t) => [[0, 0, 1, -2 * DEG * Math.sin(w * t)]],
  };
  const skeleton = createReferenceHumanoid({ height });
  return buildClip('demo-idle', 4, 30, true, channels, {
    skeleton,
    at: (t) => [0.012 * s * Math.sin(w * t), hips - 0.004 * s * (1 - Math.cos(2 * w * t)), 0],
  });
}

/** The demo wave: right arm raised, forearm waving at 1.5 Hz, left arm down (2 s loop, upper body). */
export function createDemoWaveClip(): ClipDef {
  const w = 2 * Math.PI * 1.5;
  const channels: Record<string, ChannelFn> = {
    spine: () => [[0, 0, 1, 2 * DEG]],
    chest: () => [[0, 1, 0, -5 * DEG]],
    leftUpperArm: () => [[0, 0, 1, -74 * DEG]],
    leftLowerArm: () => [[0, 1, 0, 10 * DEG]],
    rightShoulder: () => [[0, 0, 1, -8 * DEG]],
    rightUpperArm: () => [[0, 0, 1, -35 * DEG], [0, 1, 0, -15 * DEG]],
    rightLowerArm: (t) => [[0, 0, 1, -55 * DEG + 22 * DEG * Math.sin(w * t)]],
    rightHand: (t) => [[0, 0, 1, 10 * DEG * Math.sin(w * t - 0.6)]],
  };
  return buildClip('demo-wave', 2, 30, true, channels);
}
