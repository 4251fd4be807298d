/**
 * The no-pop bar, measured: during a speed ramp 0 -> 4 m/s and a change of travel direction
 * (forward, strafe, backward), no joint's local rotation changes between two 60 Hz frames
 * of the output by more than the largest change of that joint among the source clips
 * sampled that frame (each sampled at the phase the choreographer used) plus 3 degrees.
 */
import { describe, expect, test } from 'vitest';
import { LocomotionParamsSchema, slotClipNames, SLOT_COUNT } from '../../../src/choreographers/locomotion/params.ts';
import { JsSampledClip, type SampledClip } from '../../../src/core/clip/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { makeRig, type LocoRig } from './rig.ts';
import { directionProfile, drive, speedProfile, type RootPath } from './scenarios.ts';

const MARGIN_DEG = 3;

interface PopReport { worstExcessDeg: number; worstJoint: string; worstAt: number; maxOutDeg: number; frames: number }

/** Runs `path` and returns the largest (output change - largest source change) over joints and frames. */
function measurePops(rig: LocoRig, path: RootPath, seconds: number): PopReport {
  const names = slotClipNames(LocomotionParamsSchema.parse({}));
  const clips: (SampledClip | null)[] = names.map((n) => {
    const b = rig.library.bound(n, rig.skeleton);
    return b ? new JsSampledClip(b) : null;
  });
  const n = rig.skeleton.parents.length;
  const cur: Pose[] = clips.map(() => createPose(rig.skeleton));
  const prev: Pose[] = clips.map(() => createPose(rig.skeleton));
  const prevOut = new Float32Array(4 * n);
  const report: PopReport = { worstExcessDeg: -Infinity, worstJoint: '', worstAt: 0, maxOutDeg: 0, frames: 0 };
  let phase = 0, idle = 0, first = true;
  const at = { time: 0 };
  const origStep = rig.step.bind(rig);
  // record the phases the frame samples at, just before it runs
  rig.step = () => { phase = rig.state.phase; idle = rig.state.idleTime; origStep(); };
  drive(rig, path, seconds, () => {
    for (let i = 0; i < SLOT_COUNT; i++) {
      const c = clips[i];
      if (!c) continue;
      prev[i].r.set(cur[i].r);
      at.time = i === 0 ? idle : phase * c.bound.duration;
      c.sample(at, cur[i]);
    }
    if (!first) {
      for (let j = 0; j < n; j++) {
        let src = 0;
        for (let i = 0; i < SLOT_COUNT; i++) {
          if (!(rig.state.weights[i] > 0) || !clips[i]) continue;
          src = Math.max(src, quatAngleDeg(prev[i].r, 4 * j, cur[i].r, 4 * j));
        }
        const out = quatAngleDeg(prevOut, 4 * j, rig.shadow.r, 4 * j);
        report.maxOutDeg = Math.max(report.maxOutDeg, out);
        if (out - src > report.worstExcessDeg) {
          report.worstExcessDeg = out - src;
          report.worstJoint = rig.skeleton.jointNames[j];
          report.worstAt = rig.frame.time;
        }
      }
      report.frames++;
    }
    first = false;
    prevOut.set(rig.shadow.r);
  });
  return report;
}

describe('no pops during blends and transitions', () => {
  test('speed ramp 0 -> 4 m/s: each joint changes at most its sources\' largest change + 3 degrees a frame', () => {
    const r = measurePops(makeRig(), speedProfile([[0, 0], [0.5, 0], [6.5, 4], [8, 4]]), 8);
    console.log(`[locomotion] speed ramp: worst excess ${r.worstExcessDeg.toFixed(2)} deg (${r.worstJoint} at t=${r.worstAt.toFixed(2)} s), largest output change ${r.maxOutDeg.toFixed(1)} deg/frame over ${r.frames} frames`);
    expect(r.frames).toBeGreaterThan(400);
    expect(r.worstExcessDeg).toBeLessThanOrEqual(MARGIN_DEG);
  });

  test('direction change forward -> strafe left -> backward -> strafe right: within the same bar', () => {
    const H = Math.PI / 2;
    const path = directionProfile(1.0, [[0, 0], [1.5, 0], [2.5, H], [4, H], [5, 2 * H], [6.5, 2 * H], [7.5, 3 * H], [9, 3 * H]]);
    const r = measurePops(makeRig(), path, 9);
    console.log(`[locomotion] direction change: worst excess ${r.worstExcessDeg.toFixed(2)} deg (${r.worstJoint} at t=${r.worstAt.toFixed(2)} s), largest output change ${r.maxOutDeg.toFixed(1)} deg/frame over ${r.frames} frames`);
    expect(r.worstExcessDeg).toBeLessThanOrEqual(MARGIN_DEG);
  });
});
