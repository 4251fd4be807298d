/**
 * BVH motion data as a ClipDef. Import-time code: allocates.
 *
 * Rotations: a joint's rotation channels are Euler angles in degrees, applied in the order
 * the CHANNELS line lists them, intrinsically: for `Zrotation Xrotation Yrotation` the local
 * rotation is R = Rz * Rx * Ry (a child-space vector is turned about Y first, then X, then Z,
 * as BVH means it), so the quaternion is the product qZ * qX * qY in channel order. The file
 * frame's rotation Q (Z-up to Y-up) conjugates it: r_model = Q * r * Q^-1.
 *
 * Translations: a joint's local translation is its OFFSET with the components its position
 * channels carry replaced by the channel values (the usual reading: a root's Xposition
 * Yposition Zposition are where it is; a stretchy child's are where it sits in its parent).
 * The clip has a `t` track when any joint has a position channel; joints without one hold
 * their OFFSET there.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import type { BvhDocument } from './bvh-document.ts';
import { toModel, type BvhFrame } from './bvh-frame.ts';

const DEG = Math.PI / 180;

/** Options for {@link buildBvhClip}. */
export interface BvhClipOptions {
  readonly name: string;
  readonly loop: boolean;
}

/** Frames per second from a frame time, snapped to a whole number when within 0.01 of one. */
export function fpsFromFrameTime(frameTime: number): number {
  const fps = 1 / frameTime;
  const whole = Math.round(fps);
  return Math.abs(fps - whole) < 0.01 && whole > 0 ? whole : fps;
}

/** r = r * (rotation by `angle` radians about axis 0, 1 or 2), in float64. */
function multiplyAxis(r: Float64Array, axis: number, angle: number): void {
  const s = Math.sin(angle / 2), c = Math.cos(angle / 2);
  const x = r[0], y = r[1], z = r[2], w = r[3];
  // r * (s * e_axis, c)
  if (axis === 0) {
    r[0] = x * c + w * s; r[1] = y * c + z * s; r[2] = z * c - y * s; r[3] = w * c - x * s;
  } else if (axis === 1) {
    r[0] = x * c - z * s; r[1] = y * c + w * s; r[2] = z * c + x * s; r[3] = w * c - y * s;
  } else {
    r[0] = x * c + y * s; r[1] = y * c - x * s; r[2] = z * c + w * s; r[3] = w * c - z * s;
  }
}

/** out = q * r * conj(q) for unit q (float64). */
function conjugateBy(q: Float64Array, r: Float64Array): void {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const rx = r[0], ry = r[1], rz = r[2], rw = r[3];
  // a = q * r
  const ax = qw * rx + qx * rw + qy * rz - qz * ry;
  const ay = qw * ry + qy * rw + qz * rx - qx * rz;
  const az = qw * rz + qz * rw + qx * ry - qy * rx;
  const aw = qw * rw - qx * rx - qy * ry - qz * rz;
  // a * conj(q)
  r[0] = -aw * qx + ax * qw - ay * qz + az * qy;
  r[1] = -aw * qy + ay * qw - az * qx + ax * qz;
  r[2] = -aw * qz + az * qw - ax * qy + ay * qx;
  r[3] = aw * qw + ax * qx + ay * qy + az * qz;
}

/**
 * Builds the clip over the nodes that have channels, named by `jointNames` (indexed through
 * `nodeToJoint`).
 */
export function buildBvhClip(
  doc: BvhDocument, frame: BvhFrame, nodeToJoint: Int32Array, jointNames: readonly string[], options: BvhClipOptions,
): ClipDef {
  const animated: number[] = [];
  let hasPosition = false;
  for (let i = 0; i < doc.nodes.length; i++) {
    const node = doc.nodes[i];
    if (node.channels.length === 0 || nodeToJoint[i] < 0) continue;
    animated.push(i);
    if (node.channels.some((c) => c < 3)) hasPosition = true;
  }
  const nj = animated.length;
  const nf = doc.nFrames;
  const r = new Float32Array(4 * nj * nf);
  const t = hasPosition ? new Float32Array(3 * nj * nf) : undefined;
  const q = new Float64Array(4);
  const p = new Float64Array(3);
  const v = new Float64Array(3);
  const isRotationIdentity = frame.rotation[3] === 1;
  for (let k = 0; k < nf; k++) {
    const row = k * doc.nChannels;
    for (let c = 0; c < nj; c++) {
      const node = doc.nodes[animated[c]];
      q[0] = 0; q[1] = 0; q[2] = 0; q[3] = 1;
      p[0] = node.offset[0]; p[1] = node.offset[1]; p[2] = node.offset[2];
      for (let i = 0; i < node.channels.length; i++) {
        const ch = node.channels[i];
        const value = doc.data[row + node.firstChannel + i];
        if (ch >= 3) multiplyAxis(q, ch - 3, value * DEG);
        else p[ch] = value;
      }
      if (!isRotationIdentity) conjugateBy(frame.rotation, q);
      const o4 = (k * nj + c) * 4;
      r[o4] = q[0]; r[o4 + 1] = q[1]; r[o4 + 2] = q[2]; r[o4 + 3] = q[3];
      if (t) {
        toModel(frame, p[0], p[1], p[2], v, 0);
        const o3 = (k * nj + c) * 3;
        t[o3] = v[0]; t[o3 + 1] = v[1]; t[o3 + 2] = v[2];
      }
    }
  }
  return {
    name: options.name,
    fps: fpsFromFrameTime(doc.frameTime),
    nFrames: nf,
    joints: animated.map((i) => jointNames[nodeToJoint[i]]),
    r,
    ...(t ? { t } : {}),
    loop: options.loop,
  };
}
