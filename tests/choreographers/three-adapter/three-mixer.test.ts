/**
 * The three.js AnimationMixer adapter: a built-in clip played by threeMixer through a
 * coordinator matches the same clip played by a plain THREE.AnimationMixer on an ordinary
 * THREE.Skeleton built here (every joint within 0.5 deg over 2 s), the adapter blends with a
 * clipPlayer through an ordinary blend node, a snapshot restored mid-cross-fade replays the
 * same bits, and an unknown clip fails with a diagnostic.
 */
import { AnimationClip, AnimationMixer, Bone, QuaternionKeyframeTrack, Skeleton, VectorKeyframeTrack, type KeyframeTrack } from 'three';
import { describe, expect, test } from 'vitest';
import { clipDuration, type ClipDef } from '../../../src/core/clip/index.ts';
import type { SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { angleDeg, chain, DT, makeAdapterWorld, sameBits, Stepper } from './rig.ts';

/** An ordinary three.js skeleton and clip, built independently of the adapter. */
function plainMixer(skeleton: SkeletonDef, def: ClipDef): { mixer: AnimationMixer; bones: Bone[] } {
  const bones = skeleton.jointNames.map((name, j) => {
    const b = new Bone();
    b.name = name;
    b.position.fromArray(skeleton.restT, 3 * j);
    b.quaternion.fromArray(skeleton.restR, 4 * j);
    return b;
  });
  bones.forEach((b, j) => { if (skeleton.parents[j] >= 0) bones[skeleton.parents[j]].add(b); });
  const rootBone = bones[skeleton.parents.indexOf(-1)];
  const sk = new Skeleton(bones);
  const nc = def.joints.length;
  const times = Array.from({ length: def.nFrames }, (_, k) => k / def.fps);
  const tracks: KeyframeTrack[] = [];
  def.joints.forEach((joint, c) => {
    const j = skeleton.jointNames.includes(joint) ? skeleton.jointNames.indexOf(joint) : (skeleton.humanoid as Record<string, number>)[joint];
    if (j === undefined) return;
    const q: number[] = [], p: number[] = [];
    for (let k = 0; k < def.nFrames; k++) {
      q.push(...def.r.subarray((k * nc + c) * 4, (k * nc + c) * 4 + 4));
      if (def.t) p.push(...def.t.subarray((k * nc + c) * 3, (k * nc + c) * 3 + 3));
    }
    tracks.push(new QuaternionKeyframeTrack(`${sk.bones[j].name}.quaternion`, times, q));
    if (def.t) tracks.push(new VectorKeyframeTrack(`${sk.bones[j].name}.position`, times, p));
  });
  const mixer = new AnimationMixer(rootBone);
  mixer.clipAction(new AnimationClip(def.name, (def.nFrames - 1) / def.fps, tracks)).play();
  return { mixer, bones };
}

describe('threeMixer', () => {
  for (const clip of ['wave', 'walk']) {
    test(`"${clip}" through a coordinator matches a plain AnimationMixer on an ordinary skeleton within 0.5 deg`, () => {
      const w = makeAdapterWorld();
      const c = w.coordinator(chain({ id: 'mixer', choreographer: 'threeMixer', params: { clip } }));
      const player = w.coordinator(chain({ id: 'clip', choreographer: 'clipPlayer', params: { clip } }));
      const def = w.clips.get(clip) as ClipDef;
      const plain = plainMixer(w.skeleton, def);
      const run = new Stepper([c, player]);
      let worstPlain = 0, worstPlayer = 0, worstT = 0, moved = 0;
      const first = new Float32Array(c.finalPose.r.length);
      plain.mixer.update(0);
      for (let i = 0; i < 120; i++) {
        // Frame i shows the clip at i * DT (clipPlayer's timing): read the plain mixer, then advance it.
        if (i > 0) plain.mixer.update(DT);
        run.step();
        const r = c.finalPose.r;
        if (i === 0) first.set(r);
        for (let j = 0; j < plain.bones.length; j++) {
          const b = plain.bones[j];
          worstPlain = Math.max(worstPlain, angleDeg(r, 4 * j, [b.quaternion.x, b.quaternion.y, b.quaternion.z, b.quaternion.w], 0));
          worstT = Math.max(worstT, Math.hypot(c.finalPose.t[3 * j] - b.position.x, c.finalPose.t[3 * j + 1] - b.position.y, c.finalPose.t[3 * j + 2] - b.position.z));
          worstPlayer = Math.max(worstPlayer, angleDeg(r, 4 * j, player.finalPose.r, 4 * j));
          moved = Math.max(moved, angleDeg(r, 4 * j, first, 4 * j));
        }
      }
      console.log(`[threeMixer ${clip}] worst joint vs a plain AnimationMixer ${worstPlain.toFixed(5)} deg (translation ${(worstT * 1000).toFixed(3)} mm); vs the clipPlayer ${worstPlayer.toFixed(4)} deg; the clip moved joints up to ${moved.toFixed(1)} deg`);
      expect(moved).toBeGreaterThan(10);
      expect(worstPlain).toBeLessThan(0.5);
      expect(worstT).toBeLessThan(0.001);
      expect(worstPlayer).toBeLessThan(0.5);
      // A one-shot clip that ended within the two seconds holds its end: "idle".
      expect(c.status('mixer')).toBe(def.loop || clipDuration(def) > 119 * DT ? 'playing' : 'idle');
      expect(c.diagnostics()).toEqual([]);
    });
  }

  test('blends with a clipPlayer through an ordinary blend node', () => {
    const w = makeAdapterWorld();
    const doc = {
      params: { w: { default: 0 } },
      nodes: [
        { id: 'clip', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'idle' } },
        { id: 'mixer', type: 'choreographer', choreographer: 'threeMixer', params: { clip: 'wave' } },
        { id: 'blend', type: 'blend' },
        { id: 'output', type: 'output' },
      ],
      edges: [
        { from: 'clip', to: 'blend', weight: '(1-w)' },
        { from: 'mixer', to: 'blend', weight: 'w' },
        { from: 'blend', to: 'output' },
      ],
    };
    const a = w.coordinator(chain({ id: 'clip', choreographer: 'clipPlayer', params: { clip: 'idle' } }));
    const b = w.coordinator(chain({ id: 'mixer', choreographer: 'threeMixer', params: { clip: 'wave' } }));
    const blends = [0, 0.5, 1].map((value) => {
      const c = w.coordinator(doc);
      c.setParamNow('w', value);
      return c;
    });
    const run = new Stepper([a, b, ...blends]);
    let off0 = 0, off1 = 0, worstBetween = 0, worstHalf = 0, compared = 0;
    for (let i = 0; i < 60; i++) {
      run.step();
      const ra = a.finalPose.r, rb = b.finalPose.r;
      for (let j = 0; j < w.skeleton.parents.length; j++) {
        off0 = Math.max(off0, angleDeg(blends[0].finalPose.r, 4 * j, ra, 4 * j));
        off1 = Math.max(off1, angleDeg(blends[2].finalPose.r, 4 * j, rb, 4 * j));
        const ab = angleDeg(ra, 4 * j, rb, 4 * j);
        const toA = angleDeg(blends[1].finalPose.r, 4 * j, ra, 4 * j), toB = angleDeg(blends[1].finalPose.r, 4 * j, rb, 4 * j);
        // Between: on the arc from A to B (the two parts add up to the whole) ...
        worstBetween = Math.max(worstBetween, toA + toB - ab);
        // ... and near its middle where the two differ enough to tell.
        if (ab > 5) {
          worstHalf = Math.max(worstHalf, Math.abs(toA / ab - 0.5));
          compared++;
        }
      }
    }
    console.log(`[threeMixer blend] w=0 vs clipPlayer ${off0.toFixed(3)} deg, w=1 vs threeMixer ${off1.toFixed(3)} deg, w=0.5 off the arc ${worstBetween.toFixed(3)} deg, off its middle ${(worstHalf * 100).toFixed(1)}% (${compared} joint-frames)`);
    expect(compared).toBeGreaterThan(50);
    expect(off0).toBeLessThan(0.5);
    expect(off1).toBeLessThan(0.5);
    expect(worstBetween).toBeLessThan(0.5);
    expect(worstHalf).toBeLessThan(0.1);
  });

  test('a snapshot restored mid-cross-fade (here or in a fresh character) replays the same bits', () => {
    const w = makeAdapterWorld();
    const make = () => w.coordinator(chain({ id: 'mixer', choreographer: 'threeMixer', params: { clip: 'idle' } }));
    const c = make();
    const run = new Stepper([c]);
    run.step(30);
    expect(c.send('mixer', { type: 'play', data: { clip: 'wave', fadeIn: 0.5 } })).toBe(true);
    run.step(12);
    const snap = c.snapshot(), frame = run.frame;
    const record = (co: ReturnType<typeof make>, s: Stepper): Float32Array[] => {
      const out: Float32Array[] = [];
      for (let i = 0; i < 60; i++) {
        s.step();
        out.push(new Float32Array(co.finalPose.r));
      }
      return out;
    };
    const first = record(c, run);
    c.restore(snap);
    run.frame = frame;
    const again = record(c, run);
    const fresh = make();
    fresh.restore(snap);
    const s2 = new Stepper([fresh]);
    s2.frame = frame;
    const elsewhere = record(fresh, s2);
    for (let i = 0; i < first.length; i++) {
      expect(sameBits(again[i], first[i])).toBe(true);
      expect(sameBits(elsewhere[i], first[i])).toBe(true);
    }
    expect(c.status('mixer')).toBe('playing');
  });

  test('an unknown clip fails with a diagnostic; a bad message is refused', () => {
    const w = makeAdapterWorld();
    const c = w.coordinator(chain({ id: 'mixer', choreographer: 'threeMixer', params: { clip: 'idle' } }));
    const run = new Stepper([c]);
    run.step(2);
    expect(c.send('mixer', { type: 'play', data: { clip: 'no-such-clip' } })).toBe(true);
    expect(c.send('mixer', { type: 'play', data: { clip: 'wave', fadeIn: Number.NaN } })).toBe(false);
    run.step();
    expect(c.status('mixer')).toBe('failed');
    expect(c.diagnostics().map((d) => d.code)).toEqual(['choreographer/bad-message', 'choreographer/unknown-clip']);
    c.send('mixer', { type: 'stop' });
    run.step();
    expect(c.status('mixer')).toBe('failed');
    const held = new Float32Array(c.finalPose.r);
    run.step(10);
    expect(sameBits(c.finalPose.r, held)).toBe(true); // stopped: the last pose holds
    c.send('mixer', { type: 'play', data: { clip: 'wave' } });
    run.step();
    expect(c.status('mixer')).toBe('playing');
  });
});
