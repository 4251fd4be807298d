/**
 * Root-motion extraction: a travelling clip becomes an in-place clip plus a velocity track
 * (DESIGN.md section 2: navigation owns the root; the hips keep only bob and sway).
 * Bake-time code: allocates.
 *
 * 1. The hips' model-space position p_k and heading h_k per frame (heading: the yaw of the
 *    hips' rotation from rest applied to +Z, unwrapped).
 * 2. The travel c_k and the smoothed heading: for a looping clip the straight line from the
 *    first frame to the last (a loop's sway repeats, so its ends agree and the in-place loop
 *    stays seamless); otherwise a centred moving average over `windowS` (default 1 s, about a
 *    gait cycle), which keeps curves and starts and stops.
 * 3. In place: the hips' horizontal position becomes p_k - c_k, less its mean, plus the rest
 *    hips position (the sway, centred where the rest pose has the hips: the character's
 *    origin for most rigs); the height, and every rotation, stay as they are.
 * 4. Velocity: dc/dt by central differences, turned into the character frame by -h_k
 *    (+Z forward, +X the character's left). The turn rate is the heading change over the clip.
 */
import { bindClip, type ClipDef } from '../../core/clip/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { qConjugate, qMultiply, qRotateVec3 } from '../../core/math/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { createPoseBuffers64, forwardKinematics64, restWorld64, setRest64, writeClipFrame64 } from './clip-frames.ts';

/** Options for {@link extractRootMotion}. */
export interface RootMotionOptions {
  /** Moving-average window for clips that do not loop, seconds. Default 1. */
  windowS?: number;
}

/** What {@link extractRootMotion} gives. */
export interface RootMotionResult {
  /** The clip in place: hips horizontal travel removed (bob and sway kept), with metadata. */
  readonly clip: ClipDef;
  /** Root velocity per frame in the character frame, m/s. Layout: frame k at 3k..3k+2 (x y z). */
  readonly velocity: Float32Array;
  /** The mean of `velocity`, m/s. */
  readonly averageVelocity: [number, number, number];
  /** Mean turning rate about +Y, rad/s (positive turns +Z toward +X). */
  readonly turnRate: number;
  readonly diagnostics: readonly Diagnostic[];
}

function unchanged(clip: ClipDef, message: string): RootMotionResult {
  return {
    clip, velocity: new Float32Array(3 * Math.max(0, clip.nFrames)), averageVelocity: [0, 0, 0], turnRate: 0,
    diagnostics: [diagnostic('retarget/root-motion-no-hips', ['clip', clip.name], message)],
  };
}

/** Smooths series x (n values) in place into out: a line from x[0] to x[n-1], or a centred average. */
function smooth(x: Float64Array, out: Float64Array, loop: boolean, halfWindow: number): void {
  const n = x.length;
  if (loop || n < 3) {
    for (let k = 0; k < n; k++) out[k] = n > 1 ? x[0] + ((x[n - 1] - x[0]) * k) / (n - 1) : x[0];
    return;
  }
  for (let k = 0; k < n; k++) {
    const h = Math.min(halfWindow, k, n - 1 - k);
    let sum = 0;
    for (let i = k - h; i <= k + h; i++) sum += x[i];
    out[k] = sum / (2 * h + 1);
  }
}

/**
 * Extracts the root motion of `clip` on `skeleton` (whose humanoid map names the hips).
 * A clip without a hips translation comes back unchanged, with zero velocity and a warning.
 */
export function extractRootMotion(clip: ClipDef, skeleton: SkeletonDef, options: RootMotionOptions = {}): RootMotionResult {
  const hips = skeleton.humanoid.hips;
  if (hips === undefined) return unchanged(clip, 'The skeleton has no hips bone in its humanoid map.');
  const bound = bindClip(clip, skeleton);
  const channel = bound.targets.indexOf(hips);
  const nf = clip.nFrames, nj = clip.joints.length;
  if (clip.t === undefined || channel < 0 || nf < 1 || clip.t.length !== 3 * nj * nf) {
    return unchanged(clip, `Clip "${clip.name}" has no hips translation to take root motion from.`);
  }
  // 1. hips positions and headings
  const px = new Float64Array(nf), pz = new Float64Array(nf), yaw = new Float64Array(nf);
  const pose = createPoseBuffers64(skeleton);
  const rest = restWorld64(skeleton);
  const restR = rest.worldR.subarray(4 * hips, 4 * hips + 4);
  const invRest = qConjugate(new Float64Array(4), 0, restR, 0);
  const delta = new Float64Array(4), fwd = new Float64Array(3), z = Float64Array.of(0, 0, 1);
  // parents' world transforms per frame, to turn the new hips position back into local space
  const parentT = new Float64Array(3 * nf), parentR = new Float64Array(4 * nf);
  const p = skeleton.parents[hips];
  for (let k = 0; k < nf; k++) {
    setRest64(pose, skeleton);
    writeClipFrame64(bound, k, pose);
    forwardKinematics64(skeleton, pose);
    px[k] = pose.worldT[3 * hips];
    pz[k] = pose.worldT[3 * hips + 2];
    qMultiply(delta, 0, pose.worldR, 4 * hips, invRest, 0);
    qRotateVec3(fwd, 0, delta, 0, z, 0);
    let h = Math.atan2(fwd[0], fwd[2]);
    if (k > 0) h += 2 * Math.PI * Math.round((yaw[k - 1] - h) / (2 * Math.PI));
    yaw[k] = h;
    if (p >= 0) {
      parentT.set(pose.worldT.subarray(3 * p, 3 * p + 3), 3 * k);
      parentR.set(pose.worldR.subarray(4 * p, 4 * p + 4), 4 * k);
    } else parentR[4 * k + 3] = 1;
  }
  // 2. travel and heading
  const halfWindow = Math.max(1, Math.round(((options.windowS ?? 1) * clip.fps) / 2));
  const cx = new Float64Array(nf), cz = new Float64Array(nf), heading = new Float64Array(nf);
  smooth(px, cx, clip.loop, halfWindow);
  smooth(pz, cz, clip.loop, halfWindow);
  smooth(yaw, heading, clip.loop, halfWindow);
  // 3. in place
  let mx = 0, mz = 0;
  for (let k = 0; k < nf; k++) { mx += px[k] - cx[k]; mz += pz[k] - cz[k]; }
  // centred on where the rest pose has the hips (the character's origin for most rigs)
  mx = mx / nf - rest.worldT[3 * hips];
  mz = mz / nf - rest.worldT[3 * hips + 2];
  const t = clip.t.slice();
  const world = new Float64Array(3), local = new Float64Array(3), inv = new Float64Array(4);
  for (let k = 0; k < nf; k++) {
    const i3 = (k * nj + channel) * 3;
    world[0] = px[k] - cx[k] - mx;
    world[2] = pz[k] - cz[k] - mz;
    if (p < 0) { t[i3] = world[0]; t[i3 + 2] = world[2]; continue; }
    // the hips' offset from the parent in model space: its height part stays, the horizontal
    // part becomes the in-place position
    qRotateVec3(world, 0, parentR, 4 * k, clip.t, i3);
    world[0] = px[k] - cx[k] - mx - parentT[3 * k];
    world[2] = pz[k] - cz[k] - mz - parentT[3 * k + 2];
    qConjugate(inv, 0, parentR, 4 * k);
    qRotateVec3(local, 0, inv, 0, world, 0);
    t[i3] = local[0]; t[i3 + 1] = local[1]; t[i3 + 2] = local[2];
  }
  // 4. velocity in the character frame
  const velocity = new Float32Array(3 * nf);
  let ax = 0, az = 0;
  for (let k = 0; k < nf; k++) {
    const a = Math.max(0, k - 1), b = Math.min(nf - 1, k + 1);
    const dt = b > a ? (b - a) / clip.fps : 1;
    const vx = b > a ? (cx[b] - cx[a]) / dt : 0, vz = b > a ? (cz[b] - cz[a]) / dt : 0;
    const c = Math.cos(heading[k]), s = Math.sin(heading[k]);
    velocity[3 * k] = c * vx - s * vz;
    velocity[3 * k + 2] = s * vx + c * vz;
    ax += velocity[3 * k]; az += velocity[3 * k + 2];
  }
  const averageVelocity: [number, number, number] = [ax / nf, 0, az / nf];
  const duration = nf > 1 ? (nf - 1) / clip.fps : 0;
  const turnRate = duration > 0 ? (heading[nf - 1] - heading[0]) / duration : 0;
  const inPlace: ClipDef = {
    ...clip, t,
    velocity: averageVelocity,
    speed: Math.sqrt(averageVelocity[0] * averageVelocity[0] + averageVelocity[2] * averageVelocity[2]),
    turnRate,
  };
  return { clip: inPlace, velocity, averageVelocity, turnRate, diagnostics: [] };
}
