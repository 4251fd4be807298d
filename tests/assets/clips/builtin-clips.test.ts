import { describe, expect, it } from 'vitest';
import { clipDuration, type ClipDef } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, namedMask, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import {
  BUILTIN_CLIP_NAMES, BUILTIN_GESTURE_NAMES, createBuiltinClips, FOOTSTEP_EVENTS,
} from '../../../src/assets/clips/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { createClipProbe, createShortHumanoid } from './clip-probe.ts';

const SKELETONS: readonly [string, () => SkeletonDef][] = [
  ['the reference humanoid (1.75 m)', () => createReferenceHumanoid()],
  ['a 1.55 m humanoid with other proportions and joint names', createShortHumanoid],
];

const TIME_EPS = 1e-6;

function channelMoves(clip: ClipDef, c: number, skeleton: SkeletonDef, j: number): boolean {
  const nc = clip.joints.length;
  for (let k = 0; k < clip.nFrames; k++) {
    const o = 4 * (k * nc + c);
    if (quatAngleDeg(clip.r, o, skeleton.restR, 4 * j) > 0.01) return true;
    if (clip.t) {
      for (let a = 0; a < 3; a++) if (Math.abs(clip.t[3 * (k * nc + c) + a] - skeleton.restT[3 * j + a]) > 1e-5) return true;
    }
  }
  return false;
}

/** One console.log of a plain-text table: name, duration, joints, speed, contacts, events. */
function printTable(clips: readonly ClipDef[]): void {
  const head = ['clip', 'duration s', 'frames', 'joints', 'loop', 'speed m/s', 'turn rad/s', 'foot contacts (s)', 'events (s)'];
  const rows = clips.map((c) => [
    c.name, clipDuration(c).toFixed(3), String(c.nFrames), String(c.joints.length), c.loop ? 'yes' : 'no',
    c.speed !== undefined ? c.speed.toFixed(2) : '', c.turnRate !== undefined ? c.turnRate.toFixed(3) : '',
    (c.footContacts ?? []).map((f) => `${f.foot[0].toUpperCase()} ${f.start.toFixed(2)}-${f.end.toFixed(2)}`).join(', '),
    (c.events ?? []).map((e) => `${e.name} ${e.time.toFixed(2)}`).join(', '),
  ]);
  const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (r: readonly string[]): string => r.map((v, i) => v.padEnd(widths[i])).join('  ').trimEnd();
  console.log(['built-in clips on the reference humanoid (1.75 m)', line(head), ...rows.map(line)].join('\n'));
}

describe.each(SKELETONS)('the built-in clips on %s', (_label, makeSkeleton) => {
  const skeleton = makeSkeleton();
  const clips = createBuiltinClips(skeleton);
  const byName = new Map(clips.map((c) => [c.name, c]));
  if (makeSkeleton === SKELETONS[0][1]) printTable(clips);

  it('are the listed clips, once each, in the listed order', () => {
    expect(clips.map((c) => c.name)).toEqual([...BUILTIN_CLIP_NAMES]);
  });

  it('are the same numbers every time they are generated', () => {
    const again = createBuiltinClips(makeSkeleton());
    for (let i = 0; i < clips.length; i++) {
      expect(Buffer.from(again[i].r.buffer).equals(Buffer.from(clips[i].r.buffer))).toBe(true);
      expect(again[i].joints).toEqual(clips[i].joints);
    }
  });

  it.each(BUILTIN_CLIP_NAMES)('%s has well-formed, finite frames of unit quaternions at 30 fps or more', (name) => {
    const clip = byName.get(name)!;
    const nc = clip.joints.length;
    expect(clip.fps).toBeGreaterThanOrEqual(30);
    expect(clip.nFrames).toBeGreaterThanOrEqual(2);
    expect(clip.r.length).toBe(clip.nFrames * nc * 4);
    if (clip.t) expect(clip.t.length).toBe(clip.nFrames * nc * 3);
    expect(clip.r.every(Number.isFinite)).toBe(true);
    expect(clip.t?.every(Number.isFinite) ?? true).toBe(true);
    let worst = 0;
    for (let i = 0; i < clip.r.length; i += 4) {
      worst = Math.max(worst, Math.abs(Math.hypot(clip.r[i], clip.r[i + 1], clip.r[i + 2], clip.r[i + 3]) - 1));
    }
    expect(worst).toBeLessThan(1e-5);
  });

  it.each(BUILTIN_CLIP_NAMES)('%s lists exactly the canonical joints it animates, all on the skeleton', (name) => {
    const clip = byName.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    expect(probe.bound.missing).toEqual([]);
    expect(new Set(clip.joints).size).toBe(clip.joints.length);
    clip.joints.forEach((joint, c) => {
      expect(joint in skeleton.humanoid).toBe(true);
      expect(channelMoves(clip, c, skeleton, probe.bound.targets[c]), `${name} lists ${joint} but never moves it`).toBe(true);
    });
  });

  it.each(clips.filter((c) => c.loop).map((c) => c.name))(
    '%s loops: its last frame equals its first within 0.5 degrees and 1 mm',
    (name) => {
      const clip = byName.get(name)!;
      const nc = clip.joints.length, last = clip.nFrames - 1;
      let angle = 0, offset = 0;
      for (let c = 0; c < nc; c++) {
        angle = Math.max(angle, quatAngleDeg(clip.r, 4 * c, clip.r, 4 * (last * nc + c)));
        if (clip.t) for (let a = 0; a < 3; a++) offset = Math.max(offset, Math.abs(clip.t[3 * c + a] - clip.t[3 * (last * nc + c) + a]));
      }
      expect(angle).toBeLessThan(0.5);
      expect(offset).toBeLessThan(1e-3);
    },
  );

  it('loops the idles and cycles and plays the transitions, gestures, jump and flinch once', () => {
    const loops = clips.filter((c) => c.loop).map((c) => c.name);
    expect(loops).toEqual(['idle', 'walk', 'run', 'walk-backward', 'strafe-left', 'strafe-right', 'turn-left', 'turn-right', 'sit-idle']);
  });

  it.each(BUILTIN_CLIP_NAMES)('%s has its events and foot contacts inside its duration', (name) => {
    const clip = byName.get(name)!;
    const d = clipDuration(clip);
    for (const e of clip.events ?? []) {
      expect(e.time).toBeGreaterThanOrEqual(0);
      expect(e.time).toBeLessThanOrEqual(d + TIME_EPS);
      if (clip.loop) expect(e.time).toBeLessThan(d - TIME_EPS); // t = duration is t = 0 again
    }
    for (const f of clip.footContacts ?? []) {
      for (const t of [f.start, f.end]) {
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThanOrEqual(d + TIME_EPS);
      }
      if (!clip.loop) expect(f.end).toBeGreaterThan(f.start);
    }
  });

  it.each(BUILTIN_CLIP_NAMES.filter((n) => ['walk', 'run', 'walk-backward', 'strafe-left', 'strafe-right', 'turn-left', 'turn-right', 'jump'].includes(n)))(
    '%s marks every foot landing with a footstep event at the contact start',
    (name) => {
      const clip = byName.get(name)!;
      const contacts = clip.footContacts ?? [];
      expect(contacts.length).toBeGreaterThanOrEqual(2);
      for (const f of contacts) {
        if (!clip.loop && f.start === 0) continue; // standing there from the start: no landing
        const event = FOOTSTEP_EVENTS[f.foot];
        expect(clip.events?.some((e) => e.name === event && Math.abs(e.time - f.start) < TIME_EPS), `${event} at ${f.start}`).toBe(true);
      }
      const steps = (clip.events ?? []).filter((e) => e.name === FOOTSTEP_EVENTS.left || e.name === FOOTSTEP_EVENTS.right);
      expect(steps.length).toBe(contacts.filter((f) => clip.loop || f.start > 0).length);
    },
  );

  it('gives the locomotion clips their velocity, speed and (for turns) turn rate', () => {
    const expectVelocity = (name: string, v: [number, number, number]): void => {
      const clip = byName.get(name)!;
      expect(clip.velocity).toEqual(v);
      expect(clip.speed).toBeCloseTo(Math.hypot(...v), 9);
    };
    expectVelocity('walk', [0, 0, 1.4]);
    expectVelocity('run', [0, 0, 3.5]);
    expectVelocity('walk-backward', [0, 0, -1]);
    expectVelocity('strafe-left', [0.7, 0, 0]);
    expectVelocity('strafe-right', [-0.7, 0, 0]);
    expect(byName.get('turn-left')!.turnRate).toBeGreaterThan(0.5);
    expect(byName.get('turn-right')!.turnRate).toBeLessThan(-0.5);
    expect(byName.get('turn-left')!.velocity).toEqual([0, 0, 0]);
  });

  it.each(BUILTIN_GESTURE_NAMES)('the gesture %s animates no leg or hips joint and carries no translation', (name) => {
    const clip = byName.get(name)!;
    const lower = namedMask(skeleton, 'lowerBody');
    const probe = createClipProbe(clip, skeleton);
    for (let c = 0; c < clip.joints.length; c++) expect(lower[probe.bound.targets[c]], clip.joints[c]).toBe(0);
    expect(clip.t).toBeUndefined();
  });

  it('holds the arms a gesture does not use relaxed, so an upper-body shadow never shows the T-pose', () => {
    for (const name of BUILTIN_GESTURE_NAMES) {
      const joints = byName.get(name)!.joints;
      for (const j of ['leftUpperArm', 'leftLowerArm', 'rightUpperArm', 'rightLowerArm', 'head']) expect(joints, name).toContain(j);
    }
  });

  it('names the hand-off moments and the other landmarks', () => {
    const has = (clip: string, event: string): boolean => byName.get(clip)!.events?.some((e) => e.name === event) ?? false;
    expect(has('hand-over', 'release')).toBe(true);
    expect(has('take', 'grab')).toBe(true);
    expect(has('sit-down', 'seated')).toBe(true);
    expect(has('stand-up', 'seatLeft')).toBe(true);
    expect(has('jump', 'takeoff') && has('jump', 'land')).toBe(true);
    for (const beat of ['beat-open-palms', 'beat-chop', 'beat-sweep']) expect(has(beat, 'stroke')).toBe(true);
  });
});

describe('createBuiltinClips on a skeleton it cannot use', () => {
  it('throws naming a missing bone', () => {
    const s = createReferenceHumanoid();
    const humanoid = { ...s.humanoid };
    delete humanoid.leftFoot;
    expect(() => createBuiltinClips({ ...s, humanoid })).toThrow(/\[clips\].*leftFoot/);
  });

  it('throws on a rest rotation that is not the identity', () => {
    const s = createReferenceHumanoid();
    const restR = Float32Array.from(s.restR);
    restR.set([0, 0, Math.SQRT1_2, Math.SQRT1_2], 4 * s.humanoid.leftUpperArm!);
    expect(() => createBuiltinClips({ ...s, restR })).toThrow(/\[clips\].*rest rotation/);
  });
});
