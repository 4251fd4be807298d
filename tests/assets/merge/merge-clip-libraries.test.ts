import { readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { mapHumanoid, type ImportResult, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { importFile, isSameSkeleton, mergeClipLibraries, summarizeRetarget, traceClip } from '../../../src/assets/merge/index.ts';
import { retargetClip } from '../../../src/assets/retarget/index.ts';
import { bindClip, clipDuration, type ClipDef } from '../../../src/core/clip/index.ts';
import { DIAGNOSTIC_CATALOGUE, type Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { createReferenceHumanoid, createSkeletonDef, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { makeMixamoFbx } from '../fbx/fbx-fixture.ts';
import { FIXTURE_DIR, HAS_FIXTURES } from '../integration/fixture-files.ts';
import { makeWalkClip } from '../retarget/fixtures.ts';

const builtin = createBuiltinSkeleton();
const reference = createReferenceHumanoid();

/** An import result around a skeleton and its clips (what an importer would hand back). */
function asImport(skeleton: SkeletonDef, clips: ClipDef[]): ImportSuccess {
  const mapping = mapHumanoid(skeleton);
  return {
    ok: true, skeleton, clips, mapping, diagnostics: [],
    report: {
      format: 'glb', heightM: 1.75, originalHeight: 1.75, rescaled: false, scale: 1, correction: { rotation: [0, 0, 0, 1], scale: 1, offset: [0, 0, 0] },
      units: 'm', upAxis: '+Y', sourceUpAxis: '+Y', forwardAxis: '+Z', facingFrom: 'default', armAngleDeg: 0, restPose: 'T-pose', lacks: mapping.lacks, nJoints: skeleton.parents.length,
    },
  };
}

const walkOn = (s: SkeletonDef, name = 'walk'): ClipDef => ({ ...makeWalkClip(s, { fps: 30, cycles: 1 }), name });
const codes = (ds: readonly Diagnostic[]): string[] => ds.map((d) => d.code);

/** A four-legged chain: no humanoid. */
function quadruped(): SkeletonDef {
  return createSkeletonDef([
    { name: 'root', parent: null, t: [0, 0.5, 0] }, { name: 'spine', parent: 'root', t: [0, 0, 0.3] },
    ...['fl', 'fr', 'bl', 'br'].flatMap((leg, i) => [
      { name: `${leg}1`, parent: i < 2 ? 'spine' : 'root', t: [i % 2 ? -0.1 : 0.1, -0.2, 0] as [number, number, number] },
      { name: `${leg}2`, parent: `${leg}1`, t: [0, -0.25, 0] as [number, number, number] },
    ]),
  ]);
}

describe('mergeClipLibraries', () => {
  it('takes clips of the character\'s own skeleton as they are', () => {
    const walk = walkOn(builtin);
    const out = mergeClipLibraries({ skeleton: builtin }, [asImport(builtin, [walk])]);
    expect(out.clips).toHaveLength(1);
    expect(out.clips[0]).toBe(walk);
    expect(out.diagnostics).toEqual([]);
    expect(isSameSkeleton(builtin, createBuiltinSkeleton())).toBe(true);
    expect(isSameSkeleton(builtin, reference)).toBe(false);
  });

  it('retargets clips of another humanoid onto the character by the humanoid mapping', () => {
    const walk = walkOn(reference);
    const out = mergeClipLibraries({ skeleton: builtin }, [asImport(reference, [walk])], { fileNames: ['walk.glb'] });
    expect(out.clips).toHaveLength(1);
    const merged = out.clips[0];
    const direct = retargetClip(walk, reference, builtin);
    if (!direct.ok) throw new Error('retarget failed');
    expect(merged.joints).toEqual(direct.clip.joints);
    expect(Array.from(merged.r)).toEqual(Array.from(direct.clip.r));
    expect(bindClip(merged, builtin).missing).toEqual([]);
    const d = out.diagnostics.find((x) => x.code === 'merge/retargeted');
    expect(d?.message).toContain('"walk.glb"');
    expect(d?.path).toEqual(['files', 0]);
  });

  it('renames a clip whose name is taken, by the base or an earlier file', () => {
    const base = { skeleton: builtin, clips: [walkOn(builtin, 'walk')] };
    const out = mergeClipLibraries(base, [asImport(builtin, [walkOn(builtin, 'walk')]), asImport(reference, [walkOn(reference, 'walk'), walkOn(reference, 'run')])]);
    expect(out.clips.map((c) => c.name)).toEqual(['walk', 'walk 2', 'walk 3', 'run']);
    const renamed = out.diagnostics.filter((d) => d.code === 'merge/clip-renamed');
    expect(renamed.map((d) => d.path)).toEqual([['files', 0, 'clips', 'walk'], ['files', 1, 'clips', 'walk']]);
    expect(renamed[1].message).toContain('"walk 3"');
  });

  it('leaves out files that failed, bring no clips or do not map, and clips that cannot be retargeted, saying which', () => {
    const failed: ImportResult = { ok: false, diagnostics: [{ code: 'import/truncated', severity: 'error', path: [], message: 'The GLB is cut short.' }] };
    const fox = asImport(quadruped(), [{ name: 'trot', fps: 30, nFrames: 2, joints: ['fl1'], r: new Float32Array([0, 0, 0, 1, 0, 0.1, 0, 0.995]), loop: false }]);
    const unbound: ClipDef = { name: 'tail-wag', fps: 30, nFrames: 1, joints: ['tail'], r: new Float32Array([0, 0, 0, 1]), loop: false };
    const out = mergeClipLibraries({ skeleton: builtin }, [failed, asImport(reference, []), fox, asImport(reference, [unbound, walkOn(reference)])],
      { fileNames: ['broken.glb', 'empty.glb', 'fox.glb', 'mixed.glb'] });
    expect(out.clips.map((c) => c.name)).toEqual(['walk']);
    expect(codes(out.diagnostics)).toEqual(['merge/file-failed', 'merge/no-clips', 'merge/not-humanoid', 'merge/clip-failed', 'merge/retargeted']);
    expect(out.diagnostics[0].message).toContain('"broken.glb"');
    expect(out.diagnostics[0].message).toContain('import/truncated');
    expect(out.diagnostics[2].message).toContain('"fox.glb"');
    expect(out.diagnostics[3].path).toEqual(['files', 3, 'clips', 'tail-wag']);
    expect(out.diagnostics.map((d) => d.path[1])).toEqual([0, 1, 2, 3, 3]);
  });

  it('names files by number without file names, and refuses a base that maps no humanoid', () => {
    const out = mergeClipLibraries({ skeleton: quadruped() }, [asImport(reference, [walkOn(reference)])]);
    expect(out.clips).toEqual([]);
    expect(out.diagnostics[0].code).toBe('merge/not-humanoid');
    expect(out.diagnostics[0].message).toMatch(/^file 1: the character's skeleton maps no humanoid hips/);
  });

  it('gives every merge/ code of the catalogue in some case', async () => {
    const seen = new Set<string>();
    const add = (ds: readonly Diagnostic[]): void => { for (const d of ds) seen.add(d.code); };
    const failed: ImportResult = { ok: false, diagnostics: [] };
    const unbound: ClipDef = { name: 'walk', fps: 30, nFrames: 1, joints: ['tail'], r: new Float32Array([0, 0, 0, 1]), loop: false };
    add(mergeClipLibraries({ skeleton: builtin, clips: [walkOn(builtin)] }, [failed, asImport(reference, []), asImport(quadruped(), [unbound]), asImport(reference, [unbound, walkOn(reference)])]).diagnostics);
    add((await importFile(new Uint8Array(4), 'scene.obj')).diagnostics);
    const none = summarizeRetarget(asImport(reference, []));
    add(none.diagnostics);
    const catalogue = Object.keys(DIAGNOSTIC_CATALOGUE).filter((c) => c.startsWith('merge/')).sort();
    expect([...seen].filter((c) => c.startsWith('merge/')).sort()).toEqual(catalogue);
  });
});

describe('merging real files', () => {
  it('merges Mixamo-style downloads (one clip each, its own rig copy) onto the first one\'s skeleton and onto the built-in humanoid', async () => {
    const downloads = [
      await importFile(makeMixamoFbx().bytes, 'Walking.fbx'),
      await importFile(makeMixamoFbx({ prefix: '', durationS: 2 }).bytes, 'Walking.fbx'),
      await importFile(makeMixamoFbx({ durationS: 0.5, format: 'binary' }).bytes, 'Running.fbx'),
    ];
    const first = downloads[0];
    if (!first.ok) throw new Error('import failed');
    // the second download names its bones without the prefix: another rig, retargeted
    const own = mergeClipLibraries({ skeleton: first.skeleton }, downloads, { fileNames: ['Walking.fbx', 'Walking (1).fbx', 'Running.fbx'] });
    expect(own.clips.map((c) => c.name)).toEqual(['Walking', 'Walking 2', 'Running']);
    expect(own.clips[0]).toBe(first.clips[0]);
    expect(codes(own.diagnostics)).toEqual(['merge/retargeted', 'merge/clip-renamed']);
    expect(clipDuration(own.clips[1])).toBeCloseTo(2, 6);
    for (const c of own.clips) expect(bindClip(c, first.skeleton).missing).toEqual([]);
    const onBuiltin = mergeClipLibraries({ skeleton: builtin }, downloads);
    expect(onBuiltin.clips).toHaveLength(3);
    for (const c of onBuiltin.clips) {
      expect(bindClip(c, builtin).missing).toEqual([]);
      const t = traceClip(builtin, c);
      expect(t.finite).toBe(true);
      expect(Math.min(...t.lowestSole)).toBeGreaterThan(-0.03);
    }
  });

  it.skipIf(!HAS_FIXTURES)('merges RobotExpressive\'s 14 clips and idle_loop.vrma onto the built-in humanoid', async () => {
    const read = async (rel: string): Promise<ImportResult> => importFile(new Uint8Array(readFileSync(path.resolve(FIXTURE_DIR, rel))), path.basename(rel));
    const robot = await read('characters/RobotExpressive.glb'), idle = await read('motion/idle_loop.vrma'), fox = await read('characters/Fox.glb');
    const out = mergeClipLibraries({ skeleton: builtin }, [robot, idle, fox], { fileNames: ['RobotExpressive.glb', 'idle_loop.vrma', 'Fox.glb'] });
    expect(out.clips).toHaveLength(15);
    expect(new Set(out.clips.map((c) => c.name)).size).toBe(15);
    expect(out.clips.map((c) => c.name)).toEqual(expect.arrayContaining(['Walking', 'Wave', 'Idle', 'idle_loop']));
    expect(codes(out.diagnostics)).toEqual(['merge/retargeted', 'merge/retargeted', 'merge/not-humanoid']);
    expect(out.diagnostics[2].message).toContain('"Fox.glb"');
    for (const c of out.clips) {
      expect(bindClip(c, builtin).missing).toEqual([]);
      expect(traceClip(builtin, c).finite).toBe(true);
    }
    const idleClip = out.clips.find((c) => c.name === 'idle_loop') as ClipDef;
    expect(clipDuration(idleClip)).toBeCloseTo(10.375, 3);
    expect(Math.min(...traceClip(builtin, idleClip).lowestSole)).toBeGreaterThan(-0.03);
  });
});
