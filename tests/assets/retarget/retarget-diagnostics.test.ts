import { describe, expect, it } from 'vitest';
import { extractRootMotion, retargetClip } from '../../../src/assets/retarget/index.ts';
import type { ClipDef } from '../../../src/core/clip/index.ts';
import { DIAGNOSTIC_CATALOGUE, type DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { makeWalkClip, playWorld } from './fixtures.ts';

const ref = createReferenceHumanoid();
const walk = makeWalkClip(ref);

function codes(clip: ClipDef, source: SkeletonDef, target: SkeletonDef): DiagnosticCode[] {
  return retargetClip(clip, source, target).diagnostics.map((d) => d.code);
}

/** The reference humanoid with its humanoid map filtered. */
function withHumanoid(keep: (bone: string) => boolean): SkeletonDef {
  return { ...ref, humanoid: Object.fromEntries(Object.entries(ref.humanoid).filter(([b]) => keep(b))) };
}

describe('retargetClip diagnostics', () => {
  it('refuses a skeleton without hips', () => {
    const result = retargetClip(walk, withHumanoid((b) => b !== 'hips'), ref);
    expect(result.ok).toBe(false);
    expect(result.diagnostics.map((d) => d.code)).toEqual(['retarget/missing-hips']);
    expect(result.diagnostics[0].path).toEqual(['source']);
    expect(retargetClip(walk, ref, withHumanoid((b) => b !== 'hips')).diagnostics[0].path).toEqual(['target']);
  });

  it('refuses a clip whose arrays do not match its joints', () => {
    expect(codes({ ...walk, r: walk.r.subarray(4) }, ref, ref)).toEqual(['retarget/bad-clip']);
    expect(codes({ ...walk, nFrames: 0 }, ref, ref)).toEqual(['retarget/bad-clip']);
  });

  it('refuses a clip none of whose joints is in the source', () => {
    const renamed: ClipDef = { ...walk, joints: walk.joints.map((j) => `x_${j}`) };
    const result = retargetClip(renamed, ref, ref);
    expect(result.ok).toBe(false);
    expect(result.diagnostics.map((d) => d.code)).toEqual(['retarget/clip-unbound']);
  });

  it('warns about clip joints the source lacks', () => {
    const joints = [...walk.joints];
    joints[1] = 'tail';
    expect(codes({ ...walk, joints }, ref, ref)).toContain('retarget/clip-joints-missing');
  });

  it('says which target bones the source lacks', () => {
    const result = retargetClip(walk, withHumanoid((b) => !b.includes('Thumb')), ref);
    expect(result.ok).toBe(true);
    const d = result.diagnostics.find((x) => x.code === 'retarget/bones-missing');
    expect(d?.message).toContain('leftThumbProximal');
  });

  it('moves the hips unscaled, with a warning, when a skeleton has no feet', () => {
    const result = retargetClip(walk, ref, withHumanoid((b) => !b.endsWith('Foot') && !b.endsWith('Toes')));
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.legRatio).toBe(1);
    expect(result.diagnostics.map((d) => d.code)).toContain('retarget/no-legs');
  });

  it('lists bones whose rest directions differ and were aligned (an A-pose target)', () => {
    const aPose: SkeletonDef = { ...ref, restR: ref.restR.slice() };
    const arm = ref.humanoid.leftUpperArm as number;
    // the left arm points along +X; turning it about -Z by 40 degrees lowers it
    const a = (-40 * Math.PI) / 180;
    aPose.restR.set([0, 0, Math.sin(a / 2), Math.cos(a / 2)], 4 * arm);
    const result = retargetClip(walk, ref, aPose);
    const d = result.diagnostics.find((x) => x.code === 'retarget/rest-aligned');
    expect(d?.message).toMatch(/leftUpperArm \(40 deg\)/);
    // and the aligned arm points where the source's T-pose arm points
    if (!result.ok) throw new Error('retarget failed');
    const ws = playWorld(ref, walk), wt = playWorld(aPose, result.clip);
    const lower = ref.humanoid.leftLowerArm as number;
    for (const k of [0, 17, 40]) {
      const dir = (t: Float32Array) => [0, 1, 2].map((i) => t[3 * lower + i] - t[3 * arm + i]);
      const u = dir(ws.t[k]), v = dir(wt.t[k]);
      const cos = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (Math.hypot(...u) * Math.hypot(...v));
      expect((Math.acos(Math.min(1, cos)) * 180) / Math.PI).toBeLessThan(0.1);
    }
  });

  it('has a test for every retarget/ code of the catalogue', () => {
    const seen = new Set<string>();
    const add = (ds: readonly { code: string }[]) => { for (const d of ds) seen.add(d.code); };
    add(retargetClip(walk, withHumanoid((b) => b !== 'hips'), ref).diagnostics);
    add(retargetClip({ ...walk, nFrames: 0 }, ref, ref).diagnostics);
    add(retargetClip({ ...walk, joints: walk.joints.map((j) => `x_${j}`) }, ref, ref).diagnostics);
    add(retargetClip({ ...walk, joints: ['tail', ...walk.joints.slice(1)] }, withHumanoid((b) => !b.includes('Thumb')), withHumanoid((b) => !b.endsWith('Foot'))).diagnostics);
    const aPose: SkeletonDef = { ...ref, restR: ref.restR.slice() };
    aPose.restR.set([0, 0, -0.34, 0.94], 4 * (ref.humanoid.leftUpperArm as number));
    add(retargetClip(walk, ref, aPose).diagnostics);
    add(extractRootMotion({ ...walk, t: undefined }, ref).diagnostics);
    const catalogue = Object.keys(DIAGNOSTIC_CATALOGUE).filter((c) => c.startsWith('retarget/')).sort();
    expect([...seen].sort()).toEqual(catalogue);
  });
});
