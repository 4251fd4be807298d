/**
 * Step 5 of import: every glTF animation resampled onto a uniform grid and baked into joint
 * space with the skeleton's correction. The grid spans the animation's first to last key at
 * the source's own rate when its keys are uniform, 15 to 120 Hz and not cubic (else 30 Hz),
 * nudged so that a whole number of steps covers the span exactly. A clip lists the joints it animates: those whose node, or
 * a node between it and its parent joint, has a rotation or translation channel.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { readAnimationTracks, sampleTrack, type Track } from './animation-tracks.ts';
import { bakeJointWorld, createBakeScratch, localFromWorld, type Correction } from './bake.ts';
import type { GltfContainer } from './gltf-container.ts';
import type { JointSet } from './joint-set.ts';
import type { NodeGraph } from './node-graph.ts';

/** Options for {@link buildClips}. */
export interface BuildClipsOptions {
  /** Forced resampling rate, Hz. */
  readonly fps?: number;
  readonly fallbackFps: number;
  readonly maxClipS: number;
  /** Name for an unnamed (or generically named) single clip: the file's stem. */
  readonly fileStem?: string;
  /** Keep only tracks on these nodes (VRMA: the humanoid nodes and their ancestors); default all. */
  readonly nodeFilter?: Uint8Array;
}

/** Source rates kept as they are (uniform LINEAR or STEP keys); others resample at the fallback. */
const MIN_SOURCE_FPS = 15;
const MAX_SOURCE_FPS = 120;
/** Most samples (frames x joints) one clip may hold. */
const MAX_SAMPLES = 1 << 22;
/** First and last frame within this angle (every joint) make a loop. */
const LOOP_DEG = 12;
const GENERIC_NAMES = new Set(['animation', 'take 001', 'mixamo.com', 'armatureaction', 'default', 'unreal take']);

/** For each joint: 0 not animated, 1 rotation only, 2 translation too. */
function animatedJoints(graph: NodeGraph, joints: JointSet, tracks: readonly Track[]): Uint8Array {
  const rot = new Uint8Array(graph.n), trans = new Uint8Array(graph.n);
  for (const tr of tracks) (tr.path === 'rotation' ? rot : trans)[tr.node] = 1;
  const out = new Uint8Array(joints.nodes.length);
  for (let j = 0; j < joints.nodes.length; j++) {
    const node = joints.nodes[j];
    const stop = joints.parents[j] >= 0 ? joints.nodes[joints.parents[j]] : -1;
    let flag = trans[node] ? 2 : rot[node] ? 1 : 0;
    for (let a = graph.parent[node]; a >= 0 && a !== stop; a = graph.parent[a]) if (rot[a] || trans[a]) flag = 2;
    out[j] = flag;
  }
  return out;
}

function maxLoopAngleDeg(r: Float32Array, nJoints: number, nFrames: number): number {
  let worst = 0;
  const last = (nFrames - 1) * nJoints * 4;
  for (let c = 0; c < nJoints; c++) {
    const a = 4 * c, b = last + 4 * c;
    const d = Math.abs(r[a] * r[b] + r[a + 1] * r[b + 1] + r[a + 2] * r[b + 2] + r[a + 3] * r[b + 3]);
    worst = Math.max(worst, (2 * Math.acos(Math.min(1, d)) * 180) / Math.PI);
  }
  return worst;
}

/** Resamples and bakes every animation; problems go to `diagnostics`. */
export function buildClips(
  c: GltfContainer, graph: NodeGraph, joints: JointSet, correction: Correction,
  options: BuildClipsOptions, diagnostics: Diagnostic[],
): ClipDef[] {
  const animations = c.json.animations ?? [];
  const clips: ClipDef[] = [];
  const usedNames = new Set<string>();
  let warnedScale = false, warnedWeights = false;
  const scratch = createBakeScratch(graph, joints);
  const t = new Float64Array(graph.t), r = new Float64Array(graph.r);
  const tScratch = new Float32Array(3);
  for (let ai = 0; ai < animations.length; ai++) {
    const anim = readAnimationTracks(c, ai, graph.n, diagnostics);
    const label = anim.name ?? `#${ai}`;
    if (anim.hasScale && !warnedScale) {
      warnedScale = true;
      diagnostics.push(diagnostic('import/scale-ignored', ['animations', ai], `Animation ${label} (and maybe others) has scale channels; scale stays at rest, so they were ignored.`));
    }
    if (anim.hasWeights && !warnedWeights) {
      warnedWeights = true;
      diagnostics.push(diagnostic('import/weights-ignored', ['animations', ai], `Animation ${label} (and maybe others) has morph-target weight channels, which clips do not hold; they were ignored.`));
    }
    const tracks = anim.tracks.filter((tr) => !options.nodeFilter || options.nodeFilter[tr.node]);
    const flags = animatedJoints(graph, joints, tracks);
    const listed: number[] = [];
    let hasT = false;
    for (let j = 0; j < flags.length; j++) if (flags[j]) { listed.push(j); if (flags[j] === 2) hasT = true; }
    if (listed.length === 0) {
      diagnostics.push(diagnostic('import/empty-clip', ['animations', ai], `Animation ${label} moves no skeleton joint; it was left out.`));
      continue;
    }
    const span = anim.end - anim.start;
    if (!(span >= 0 && span <= options.maxClipS)) {
      diagnostics.push(diagnostic('import/clip-skipped', ['animations', ai], `Animation ${label} lasts ${span} s, beyond the ${options.maxClipS} s cap; it was skipped.`));
      continue;
    }
    const cubic = tracks.some((tr) => tr.interpolation === 'CUBICSPLINE');
    const src = anim.sourceFps;
    const rate = options.fps ?? (src !== null && src >= MIN_SOURCE_FPS && src <= MAX_SOURCE_FPS && !cubic ? src : options.fallbackFps);
    const steps = span > 0 ? Math.max(1, Math.round(span * rate)) : 0;
    const nFrames = steps + 1;
    const nL = listed.length;
    if (nFrames * nL > MAX_SAMPLES) {
      diagnostics.push(diagnostic('import/clip-skipped', ['animations', ai], `Animation ${label} would need ${nFrames} frames of ${nL} joints, over the cap of ${MAX_SAMPLES} samples; it was skipped.`));
      continue;
    }
    // a whole number of steps over the span; the source's own rate when it already fits (float32 key times)
    const exact = span > 0 ? steps / span : rate;
    const fps = Math.abs(exact - rate) <= 1e-4 * rate ? rate : exact;
    const outR = new Float32Array(nFrames * nL * 4);
    const outT = hasT ? new Float32Array(nFrames * nL * 3) : undefined;
    t.set(graph.t); r.set(graph.r);
    for (let k = 0; k < nFrames; k++) {
      const time = k === steps ? anim.end : anim.start + (k * span) / steps;
      for (const tr of tracks) {
        if (tr.path === 'rotation') sampleTrack(tr, time, r, 4 * tr.node);
        else sampleTrack(tr, time, t, 3 * tr.node);
      }
      bakeJointWorld(graph, joints, t, r, graph.s, correction, scratch);
      for (let ci = 0; ci < nL; ci++) {
        const o = k * nL + ci;
        if (outT) localFromWorld(joints.parents, scratch.p, scratch.q, listed[ci], outT, 3 * o, outR, 4 * o);
        else localFromWorld(joints.parents, scratch.p, scratch.q, listed[ci], tScratch, 0, outR, 4 * o);
        if (k > 0) {
          const a = 4 * o, b = 4 * (o - nL);
          if (outR[a] * outR[b] + outR[a + 1] * outR[b + 1] + outR[a + 2] * outR[b + 2] + outR[a + 3] * outR[b + 3] < 0) {
            outR[a] = -outR[a]; outR[a + 1] = -outR[a + 1]; outR[a + 2] = -outR[a + 2]; outR[a + 3] = -outR[a + 3];
          }
        }
      }
    }
    let name = anim.name;
    if (options.fileStem && animations.length === 1 && (name === undefined || GENERIC_NAMES.has(name.toLowerCase()))) name = options.fileStem;
    name ??= `clip${ai}`;
    let unique = name;
    for (let k = 2; usedNames.has(unique); k++) unique = `${name}_${k}`;
    usedNames.add(unique);
    const clip: ClipDef = {
      name: unique, fps, nFrames, joints: listed.map((j) => joints.names[j]), r: outR,
      ...(outT ? { t: outT } : {}), loop: nFrames > 1 && maxLoopAngleDeg(outR, nL, nFrames) <= LOOP_DEG,
    };
    clips.push(clip);
  }
  return clips;
}
