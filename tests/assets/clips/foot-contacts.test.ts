import { describe, expect, it } from 'vitest';
import { clipDuration, type ClipDef, type FootContact } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { BUILTIN_CLIP_NAMES, createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createClipProbe, createShortHumanoid, restWorld, type ClipProbe } from './clip-probe.ts';

const SKELETONS: readonly [string, () => SkeletonDef][] = [
  ['the reference humanoid (1.75 m)', () => createReferenceHumanoid()],
  ['a 1.55 m humanoid with other proportions and joint names', createShortHumanoid],
];

const CONTACT_CLIPS = ['walk', 'run', 'walk-backward', 'strafe-left', 'strafe-right', 'turn-left', 'turn-right', 'jump'] as const;
const CYCLES = ['walk', 'run', 'walk-backward', 'strafe-left', 'strafe-right'] as const;
/** Contacts are checked between frames too: the clip as a player samples it. */
const SAMPLE_HZ = 120;

/** The ball of the foot (the toes joint), or the foot joint on a skeleton without toes. */
function contactJoint(skeleton: SkeletonDef, foot: 'left' | 'right'): number {
  const h = skeleton.humanoid;
  return (foot === 'left' ? h.leftToes ?? h.leftFoot : h.rightToes ?? h.rightFoot)!;
}

/** Times (unwrapped: past the end for a contact that wraps around a loop) covering a contact. */
function contactTimes(clip: ClipDef, f: FootContact): number[] {
  const d = clipDuration(clip);
  const end = f.end >= f.start ? f.end : f.end + d;
  const n = Math.max(2, Math.ceil((end - f.start) * SAMPLE_HZ));
  return Array.from({ length: n + 1 }, (_, i) => f.start + ((end - f.start) * i) / n);
}

/** A joint's world position at unwrapped time t: the root advanced by velocity * t and turned by turnRate * t. */
function worldAt(probe: ClipProbe, joint: number, t: number): [number, number, number] {
  const clip = probe.clip;
  const d = clipDuration(clip);
  probe.at(clip.loop ? t % d : Math.min(t, d));
  const [x, y, z] = probe.pos(joint);
  const a = (clip.turnRate ?? 0) * t;
  const c = Math.cos(a), s = Math.sin(a);
  const v = clip.velocity ?? [0, 0, 0];
  return [x * c + z * s + v[0] * t, y + v[1] * t, -x * s + z * c + v[2] * t];
}

describe.each(SKELETONS)('foot contacts of the built-in clips on %s', (_label, makeSkeleton) => {
  const skeleton = makeSkeleton();
  const clips = new Map(createBuiltinClips(skeleton).map((c) => [c.name, c]));
  const rest = restWorld(skeleton);

  it.each(CONTACT_CLIPS)('%s: a planted foot slides < 2 cm, stays within 2 cm of its contact height and touches the floor', (name) => {
    const clip = clips.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    for (const f of clip.footContacts!) {
      const j = contactJoint(skeleton, f.foot);
      const restY = rest[3 * j + 1]; // the joint's height above the floor when standing on it
      const samples = contactTimes(clip, f).map((t) => worldAt(probe, j, t));
      const [x0, , z0] = samples[0];
      const slide = Math.max(...samples.map(([x, , z]) => Math.hypot(x - x0, z - z0)));
      const heights = samples.map(([, y]) => y - restY);
      const label = `${name} ${f.foot} ${f.start.toFixed(2)}-${f.end.toFixed(2)}`;
      expect(slide, `${label} slide`).toBeLessThan(0.02);
      expect(Math.max(...heights.map(Math.abs)), `${label} height`).toBeLessThan(0.02);
      expect(Math.abs(Math.min(...heights)), `${label} lowest point`).toBeLessThan(0.03);
    }
  });

  it.each(BUILTIN_CLIP_NAMES)('%s never puts a foot more than 1 cm below the floor', (name) => {
    const clip = clips.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    const h = skeleton.humanoid;
    const joints = [h.leftFoot, h.rightFoot, h.leftToes, h.rightToes].filter((j): j is number => j !== undefined);
    let lowest = Infinity;
    const d = clipDuration(clip);
    const n = Math.ceil(d * SAMPLE_HZ);
    for (let i = 0; i <= n; i++) {
      probe.at((d * i) / n);
      for (const j of joints) lowest = Math.min(lowest, probe.worldT[3 * j + 1] - rest[3 * j + 1]);
    }
    expect(lowest).toBeGreaterThan(-0.01);
  });

  it.each(CYCLES)('%s: the stride over a cycle is speed * duration within 2%%', (name) => {
    const clip = clips.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    const d = clipDuration(clip);
    const speed = clip.speed!;
    const dir = clip.velocity!.map((v) => v / speed);
    for (const f of clip.footContacts!) {
      // in place, the planted foot moves backward at the clip's speed
      const j = contactJoint(skeleton, f.foot);
      const contactS = (f.end >= f.start ? f.end : f.end + d) - f.start;
      probe.at(f.start);
      const a = probe.pos(j);
      probe.at(f.end);
      const b = probe.pos(j);
      const back = (a[0] - b[0]) * dir[0] + (a[2] - b[2]) * dir[2];
      const stride = (back / contactS) * d;
      expect(Math.abs(stride - speed * d) / (speed * d), `${name} ${f.foot}`).toBeLessThan(0.02);
    }
  });

  it('walks at about 1.4 m/s and runs at about 3.5 m/s with a stride that fits the legs', () => {
    const walk = clips.get('walk')!, run = clips.get('run')!;
    expect(walk.speed).toBe(1.4);
    expect(run.speed).toBe(3.5);
    const legHeight = rest[3 * skeleton.humanoid.leftUpperLeg! + 1];
    // stride length (one cycle) between 1.2 and 1.8 leg lengths walking, 2 and 3 running
    expect(walk.speed! * clipDuration(walk) / legHeight).toBeGreaterThan(1.2);
    expect(walk.speed! * clipDuration(walk) / legHeight).toBeLessThan(1.8);
    expect(run.speed! * clipDuration(run) / legHeight).toBeGreaterThan(2);
    expect(run.speed! * clipDuration(run) / legHeight).toBeLessThan(3);
    // running has a flight phase: the two contacts never overlap
    const [l, r] = run.footContacts!;
    expect(l.end).toBeLessThan(r.start);
  });
});
