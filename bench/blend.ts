/**
 * `npm run bench -- blend [--json] [--seconds S]`: the coordinator's blend against three.js's
 * AnimationMixer doing the same work, in one process. A 32-joint skeleton, three clips
 * weighted 0.5 / 0.3 / 0.2 plus one additive layer at 0.7, for N = 150, 1000 and 2000
 * characters. Both sides run the same stages each frame: clip sampling, blending, world
 * matrices and skinning matrices. Before timing, the bench checks that both produce the same
 * final local pose within 0.5 degrees per joint. Then it measures our blend kernel alone for
 * 1000 characters x 32 joints with k = 1, 3, 6 and 8 inputs. Both sides are timed in
 * alternating rounds and each keeps its fastest round (see timeBoth).
 */
import { performance } from 'node:perf_hooks';
import * as THREE from 'three';
import { createStandardRegistry } from '../src/choreographers/index.ts';
import { createClipLibrary } from '../src/core/clip/index.ts';
import { coordinatorArenaBytes, createCoordinator, type Coordinator, type RootState, type StepClock } from '../src/core/coordinator/index.ts';
import { createWasmPoseArena, wasmClipBytes, type WasmMatrices } from '../src/core/pose/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../src/core/posegraph/index.ts';
import { computeRestInverseBind, createReferenceHumanoid, type SkeletonDef } from '../src/core/skeleton/index.ts';
import { measureBlendKernels } from './blend-kernel.ts';
import { makeBenchClip, restClip, toThreeClip } from './blend-clips.ts';

const DT = 1 / 60;
const WEIGHTS = [0.5, 0.3, 0.2];
const ADDITIVE_WEIGHT = 0.7;

function benchGraph(): PoseGraphDef {
  return {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [
      ...['a', 'b', 'c', 'add'].map((id) => ({ id, type: 'choreographer' as const, choreographer: 'clipPlayer', params: { clip: `clip-${id}` } })),
      { id: 'mix', type: 'blend' },
      { id: 'output', type: 'output' },
    ],
    edges: [
      { from: 'a', to: 'mix', weight: WEIGHTS[0] },
      { from: 'b', to: 'mix', weight: WEIGHTS[1] },
      { from: 'c', to: 'mix', weight: WEIGHTS[2] },
      { from: 'add', to: 'mix', weight: ADDITIVE_WEIGHT, additive: true },
      { from: 'mix', to: 'output' },
    ],
  };
}

interface Side {
  /** Advances every character one frame through all four stages. */
  frame(): void;
  /** Character i's local rotation of joint j (x y z w) into out. */
  rotation(i: number, j: number, out: Float64Array): void;
}

export function createOurs(skeleton: SkeletonDef, clips: ReturnType<typeof makeClips>, n: number): Side {
  const registry = createStandardRegistry();
  const v = validatePoseGraph(benchGraph(), registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  const plan = compilePoseGraph(v.graph, registry, skeleton);
  const library = createClipLibrary(clips.ours);
  const nj = skeleton.parents.length;
  // One arena for every character's poses, the clips and the matrices, as a pose worker has.
  let bytes = 65536 + (n + 1) * (coordinatorArenaBytes(plan) + 16 * 4 * nj + 64);
  for (const c of clips.ours) bytes += wasmClipBytes(c.nFrames, c.joints.length, c.t !== undefined);
  const arena = createWasmPoseArena({ capacityBytes: bytes });
  const wskel = arena.bindSkeleton(skeleton, computeRestInverseBind(skeleton));
  // World matrices are scratch for the skinning pass (what a renderer uploads is the skinning
  // matrices), so all characters share one buffer, as a pose worker does.
  const world = arena.allocMatrices(nj);
  const chars: { c: Coordinator; skin: WasmMatrices; root: RootState }[] = [];
  for (let i = 0; i < n; i++) {
    const c = createCoordinator(plan, { registry, skeleton, clips: library, arena });
    for (const id of ['a', 'b', 'c', 'add']) c.send(id, { type: 'play', data: { time: (i * 0.013) % 2 } });
    chars.push({ c, skin: arena.allocMatrices(nj), root: { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 } });
  }
  const clock: StepClock = { dt: DT, time: 0, frame: 0 };
  const rng = { next: () => 0.5 };
  return {
    frame() {
      for (let i = 0; i < chars.length; i++) {
        const ch = chars[i];
        const pose = ch.c.update(clock, ch.root, rng);
        arena.skinningMatrices(wskel, pose, world, ch.skin);
      }
      clock.frame++;
      clock.time += DT;
    },
    rotation(i, j, out) {
      const r = chars[i].c.finalPose.r;
      for (let k = 0; k < 4; k++) out[k] = r[4 * j + k];
    },
  };
}

export function createMixerSide(skeleton: SkeletonDef, clips: ReturnType<typeof makeClips>, n: number): Side {
  const nj = skeleton.parents.length;
  const chars: { mixer: THREE.AnimationMixer; root: THREE.Object3D; skeleton: THREE.Skeleton; bones: THREE.Bone[] }[] = [];
  for (let i = 0; i < n; i++) {
    const bones: THREE.Bone[] = [];
    const root = new THREE.Object3D();
    for (let j = 0; j < nj; j++) {
      const bone = new THREE.Bone();
      bone.name = skeleton.jointNames[j];
      bone.position.fromArray(skeleton.restT, 3 * j);
      bone.quaternion.fromArray(skeleton.restR, 4 * j);
      const p = skeleton.parents[j];
      (p < 0 ? root : bones[p]).add(bone);
      bones.push(bone);
    }
    root.updateMatrixWorld(true);
    const sk = new THREE.Skeleton(bones); // computes the bind-pose inverses from the rest pose
    const mixer = new THREE.AnimationMixer(root);
    const start = (i * 0.013) % 2;
    clips.three.forEach((clip, k) => {
      const action = mixer.clipAction(clip);
      if (k === 3) action.blendMode = THREE.AdditiveAnimationBlendMode;
      action.setEffectiveWeight(k === 3 ? ADDITIVE_WEIGHT : WEIGHTS[k]);
      action.time = start;
      action.play();
    });
    chars.push({ mixer, root, skeleton: sk, bones });
  }
  // our clip player samples at t, then advances; the mixer advances, then samples: align them
  for (const ch of chars) ch.mixer.update(0);
  let first = true;
  return {
    frame() {
      for (let i = 0; i < chars.length; i++) {
        const ch = chars[i];
        ch.mixer.update(first ? 0 : DT);
        ch.root.updateMatrixWorld(true);
        ch.skeleton.update();
      }
      first = false;
    },
    rotation(i, j, out) {
      const q = chars[i].bones[j].quaternion;
      out[0] = q.x; out[1] = q.y; out[2] = q.z; out[3] = q.w;
    },
  };
}

export function makeClips(skeleton: SkeletonDef) {
  const ours = [
    makeBenchClip(skeleton, 'clip-a', 1, 25),
    makeBenchClip(skeleton, 'clip-b', 2, 25),
    makeBenchClip(skeleton, 'clip-c', 3, 25),
    makeBenchClip(skeleton, 'clip-add', 4, 15),
  ];
  const three = ours.map(toThreeClip);
  THREE.AnimationUtils.makeClipAdditive(three[3], 0, toThreeClip(restClip(skeleton)));
  return { ours, three };
}

/** The largest per-joint angle in degrees between the two sides over all characters. */
export function maxDifferenceDeg(a: Side, b: Side, n: number, nj: number): number {
  const qa = new Float64Array(4), qb = new Float64Array(4);
  let worst = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < nj; j++) {
      a.rotation(i, j, qa);
      b.rotation(i, j, qb);
      const d = Math.min(1, Math.abs(qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3]));
      worst = Math.max(worst, (2 * Math.acos(d) * 180) / Math.PI);
    }
  }
  return worst;
}

/**
 * Microseconds per frame of one timed run of `frames` frames, after one untimed frame that
 * brings this side's data back into the caches (the other side's round evicted it).
 */
function timeRun(side: Side, frames: number): number {
  (globalThis as { gc?: () => void }).gc?.();
  side.frame();
  const t0 = performance.now();
  for (let f = 0; f < frames; f++) side.frame();
  return ((performance.now() - t0) * 1000) / frames;
}

/**
 * Times both sides in alternating rounds, so that whatever else the machine is doing falls on
 * both alike, and keeps each side's fastest round: interference only ever adds time, so the
 * minimum is the estimate least disturbed by it.
 */
function timeBoth(ours: Side, mixer: Side, frames: number, rounds: number): { oursUs: number; mixerUs: number } {
  let oursUs = Infinity, mixerUs = Infinity;
  const mixerFrames = Math.max(3, Math.round(frames / 4));
  for (let r = 0; r < rounds; r++) {
    oursUs = Math.min(oursUs, timeRun(ours, frames));
    mixerUs = Math.min(mixerUs, timeRun(mixer, mixerFrames));
  }
  return { oursUs, mixerUs };
}

/** Runs the benchmark; prints a table and, with --json, one JSON line. */
export async function run(args: string[]): Promise<void> {
  const json = args.includes('--json');
  const skeleton = createReferenceHumanoid();
  const clips = makeClips(skeleton);
  const nj = skeleton.parents.length;
  const rows: { n: number; oursUsPerChar: number; mixerUsPerChar: number; ratio: number; maxDiffDeg: number }[] = [];
  for (const n of [150, 1000, 2000]) {
    const ours = createOurs(skeleton, clips, n);
    const mixer = createMixerSide(skeleton, clips, n);
    for (let f = 0; f < 37; f++) { ours.frame(); mixer.frame(); }
    const maxDiffDeg = maxDifferenceDeg(ours, mixer, n, nj);
    if (!(maxDiffDeg <= 0.5)) throw new Error(`[bench] the two sides differ by ${maxDiffDeg.toFixed(3)} degrees (> 0.5) at N=${n}`);
    const frames = Math.max(10, Math.round(40000 / n));
    for (let f = 0; f < frames; f++) { ours.frame(); mixer.frame(); } // warm both
    const t = timeBoth(ours, mixer, frames, 9);
    const oursUs = t.oursUs / n, mixerUs = t.mixerUs / n;
    rows.push({ n, oursUsPerChar: round(oursUs), mixerUsPerChar: round(mixerUs), ratio: round(mixerUs / oursUs), maxDiffDeg: round(maxDiffDeg, 4) });
  }
  const kernels = measureBlendKernels({ ks: [1, 3, 6, 8] });
  const choreographers = kernels.map((k) => ({ k: k.k, msPer1000: round(k.wasmMsPer1000, 3), jsMsPer1000: round(k.jsMsPer1000, 3) }));
  console.log('N      ours us/char  mixer us/char  ratio  max diff deg');
  for (const r of rows) console.log(`${String(r.n).padEnd(6)} ${r.oursUsPerChar.toFixed(2).padStart(12)}  ${r.mixerUsPerChar.toFixed(2).padStart(13)}  ${r.ratio.toFixed(1).padStart(5)}  ${r.maxDiffDeg.toFixed(4)}`);
  console.log('\nblend kernel, 1000 characters x 32 joints');
  console.log('k   wasm ms   js ms');
  for (const c of choreographers) console.log(`${c.k}   ${c.msPer1000.toFixed(3).padStart(7)}  ${c.jsMsPer1000.toFixed(3).padStart(6)}`);
  if (json) console.log(JSON.stringify({ bench: 'blend', rows, choreographers }));
}

function round(x: number, digits = 2): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
