/**
 * Turning in place: the root turns at `turnRate` about +Y while the feet step around it.
 * In the in-place frame a planted foot turns at -turnRate about the root (so it stands still
 * in the world); each foot in turn lifts, swings its heading forward by the turn of one
 * cycle and sets down flat. Cycle: 1 s, the left foot lands at 0 and the right at 0.5 s;
 * each foot is planted for 60% of the cycle.
 */
import type { ClipDef, FootContact } from '../../core/clip/index.ts';
import { createFootTarget, type FootTarget } from './leg-ik.ts';
import { bump, DEG, hermite, smoothstep } from './keyed.ts';
import { recordClip } from './recorder.ts';
import type { ClipRig, Side } from './rig.ts';
import { qYawPitchRoll, rotateY } from './rot.ts';
import { fitStanceHeight, writeStance } from './stance.ts';
import { neutralUpperPose, writeUpperBody } from './upper-body.ts';

const FPS = 30;
const PERIOD = 1;
const DUTY = 0.6;
const LIFT = 0.05;

/** Turning rate of the turn clips, rad/s (positive: to the left). */
export const TURN_RATE = Math.PI / 2;

/** The foot at phase psi for a turn at `rate`: writes the target, returns true when planted. */
function turnFoot(rig: ClipRig, side: Side, psi: number, rate: number, target: FootTarget): boolean {
  const sweep = rate * PERIOD * DUTY; // heading change while planted
  let angle: number, lift = 0;
  const planted = psi < DUTY;
  if (planted) {
    angle = sweep / 2 - rate * PERIOD * psi;
  } else {
    const s = (psi - DUTY) / (1 - DUTY);
    const m = -0.5 * rate * PERIOD * (1 - DUTY);
    angle = hermite(-sweep / 2, m, sweep / 2, m, s);
    lift = LIFT * rig.scale * bump(s, 0.45);
  }
  rotateY(target.ankle, 0, rig.legs[side].restAnkle, 0, angle);
  target.ankle[1] += lift;
  target.yaw = angle;
  target.pitch = planted ? 0 : 6 * DEG * bump(smoothstep((psi - DUTY) / (1 - DUTY)));
  target.toeBend = 0;
  return planted;
}

function phase(side: Side, t: number): number {
  const p = t / PERIOD + (side === 0 ? 0 : 0.5);
  return p - Math.floor(p);
}

/** Builds turn-left (rate > 0) or turn-right (rate < 0). Bind-time: allocates. */
export function createTurnClip(rig: ClipRig, name: string, rate: number): ClipDef {
  const feet: [FootTarget, FootTarget] = [createFootTarget(), createFootTarget()];
  // the pelvis stays square (the root turns it); a slight forward tilt
  const hipsAt = (_t: number, T: Float64Array, R: Float64Array): void => {
    T[0] = 0; T[1] = 0; T[2] = 0;
    qYawPitchRoll(R, 0, 0, 2 * DEG, 0);
  };
  // the stance height, less a margin for the feet being turned about the root
  const height = fitStanceHeight(rig, 1, hipsAt, FPS) - 0.01 * rig.scale;
  const hipsT = new Float64Array(3), hipsR = new Float64Array(4);
  const upper = neutralUpperPose();
  const sign = Math.sign(rate);
  const rec = recordClip(rig, name, FPS, PERIOD, (r, t) => {
    hipsAt(t, hipsT, hipsR);
    // dip a little at each double support (twice a cycle)
    hipsT[1] = height - 0.008 * rig.scale * (0.5 - 0.5 * Math.cos((4 * Math.PI * t) / PERIOD));
    r.setHips(hipsT, hipsR);
    turnFoot(rig, 0, phase(0, t), rate, feet[0]);
    turnFoot(rig, 1, phase(1, t), rate, feet[1]);
    writeStance(rig, hipsT, hipsR, r.localR, feet);
    Object.assign(upper, neutralUpperPose());
    upper.headYaw = sign * 10 * DEG;
    upper.neckYaw = sign * 5 * DEG;
    upper.spineYaw = sign * 4 * DEG;
    upper.spinePitch = -2 * DEG;
    writeUpperBody(rig, upper, r.localR);
  });
  const contacts: FootContact[] = [
    { foot: 'left', start: 0, end: DUTY * PERIOD },
    { foot: 'right', start: 0.5 * PERIOD, end: (DUTY - 0.5) * PERIOD },
  ];
  return rec.finish({
    loop: true, velocity: [0, 0, 0], speed: 0, turnRate: rate, footContacts: contacts,
    events: [{ name: 'footstepLeft', time: 0 }, { name: 'footstepRight', time: 0.5 * PERIOD }],
  });
}
