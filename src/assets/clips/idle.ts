/**
 * The standing idle: an 8 s loop of breathing (two breaths), a slow weight shift from one
 * foot to the other with the pelvis tilting over the loaded leg, and a drifting gaze; the
 * arms hang relaxed. Feet stay flat at their rest places.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { DEG } from './keyed.ts';
import { recordClip } from './recorder.ts';
import type { ClipRig } from './rig.ts';
import { qYawPitchRoll } from './rot.ts';
import { fitStanceHeight, writeStance } from './stance.ts';
import { neutralUpperPose, writeUpperBody, type UpperPose } from './upper-body.ts';

const DURATION = 8;
const FPS = 30;
const TAU = 2 * Math.PI;

/** Weight shift (metres, reference size), pelvis tilt and the hips' drop below the stance height. */
const SHIFT = 0.025;
const TILT = 2 * DEG;

/** The hips of the idle at time t (before fitting the height): writes position and rotation. */
function idleHips(rig: ClipRig, t: number, hipsT: Float64Array, hipsR: Float64Array): void {
  const w = Math.sin((TAU * t) / DURATION);
  hipsT[0] = SHIFT * rig.scale * w;
  hipsT[1] = 0;
  hipsT[2] = 0.005 * rig.scale * Math.sin((2 * TAU * t) / DURATION);
  qYawPitchRoll(hipsR, 0, 1.5 * DEG * Math.sin((TAU * t) / DURATION + 0.7), 0, TILT * w);
}

/** Adds breathing (two breaths per `period`) and a drifting gaze to `out` at time t. */
export function idleUpper(t: number, period: number, out: UpperPose): UpperPose {
  const breath = 0.5 - 0.5 * Math.cos((2 * TAU * t) / period); // 0..1
  const drift = Math.sin((TAU * t) / period);
  out.spinePitch += -1.2 * DEG * breath;
  out.lShrug += 1.2 * DEG * breath;
  out.rShrug += 1.2 * DEG * breath;
  out.neckPitch += 1.5 * DEG * breath + 1 * DEG * Math.sin((3 * TAU * t) / period);
  out.headYaw += 5 * DEG * drift;
  out.headRoll += 1 * DEG * Math.sin((TAU * t) / period + 1.3);
  out.lArmOut += 1 * DEG * breath;
  out.rArmOut += 1 * DEG * breath;
  return out;
}

/** Builds the idle clip. Bind-time: allocates. */
export function createIdleClip(rig: ClipRig): ClipDef {
  const nFrames = DURATION * FPS + 1;
  const height = fitStanceHeight(rig, nFrames, (t, T, R) => idleHips(rig, t, T, R), FPS);
  const hipsT = new Float64Array(3), hipsR = new Float64Array(4);
  const upper = neutralUpperPose();
  const rec = recordClip(rig, 'idle', FPS, DURATION, (r, t) => {
    idleHips(rig, t, hipsT, hipsR);
    hipsT[1] = height - 0.004 * rig.scale * (0.5 - 0.5 * Math.cos((2 * TAU * t) / DURATION));
    r.setHips(hipsT, hipsR);
    writeStance(rig, hipsT, hipsR, r.localR);
    Object.assign(upper, neutralUpperPose());
    idleUpper(t, DURATION, upper);
    // keep the torso upright over the tilting pelvis
    upper.spineRoll = -0.8 * TILT * Math.sin((TAU * t) / DURATION);
    writeUpperBody(rig, upper, r.localR);
  });
  return rec.finish({ loop: true });
}
