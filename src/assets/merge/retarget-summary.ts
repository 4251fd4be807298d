/**
 * What `npm run inspect -- <file> --retarget builtin` adds to the report: one clip of an
 * imported file retargeted onto a target skeleton (the built-in humanoid by default) and
 * sampled at 30 Hz, with the range of the head's, the lowest foot's and the hips' heights in
 * metres. The numbers say at a glance whether the retarget stands on the floor at the right
 * size: a walk keeps its lowest foot near 0 and its head near the target's head height.
 */
import { createBuiltinSkeleton } from '../humanoid/index.ts';
import type { ImportSuccess } from '../import/index.ts';
import { retargetClip } from '../retarget/index.ts';
import type { ClipDef } from '../../core/clip/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { traceClip, valueRange } from './clip-trace.ts';

/** The `retarget` field of the inspect report; heights in metres, rounded to millimetres. */
export interface RetargetSummary {
  readonly clip: string;
  /** The head joint's height, [min, max]. */
  readonly headHeightM: readonly [number, number];
  /** The lowest foot's sole height (clip-trace.ts), [min, max]. */
  readonly footHeightM: readonly [number, number];
  /** The hips joint's height, [min, max]. */
  readonly hipsHeightM: readonly [number, number];
}

/** Options for {@link summarizeRetarget}. */
export interface RetargetSummaryOptions {
  /** The clip to retarget, by name; default the file's first. */
  clip?: string;
  /** The skeleton to retarget onto (with hips, a head or neck and both feet mapped); default `createBuiltinSkeleton()`. */
  target?: SkeletonDef;
  /** Sampling rate, Hz; default 30. */
  fps?: number;
}

/** The summary with the retargeted clip, or the diagnostics that prevented it. */
export type RetargetSummaryResult =
  | { readonly ok: true; readonly summary: RetargetSummary; readonly clip: ClipDef; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

const mm = (v: number): number => Math.round(v * 1000) / 1000;
const rounded = (r: [number, number]): readonly [number, number] => [mm(r[0]), mm(r[1])];

/**
 * Retargets the named clip (or the first) of `result` onto `options.target` (the built-in
 * humanoid by default) and measures it. Refuses with `merge/unknown-clip` when the clip is
 * not there, and with the retargeter's diagnostics when it cannot retarget (a skeleton that
 * maps no humanoid). Never throws.
 */
export function summarizeRetarget(result: ImportSuccess, options: RetargetSummaryOptions = {}): RetargetSummaryResult {
  const source = options.clip === undefined ? result.clips[0] : result.clips.find((c) => c.name === options.clip);
  if (!source) {
    const has = result.clips.map((c) => c.name).join(', ') || 'no clips';
    const what = options.clip === undefined ? 'The file has no clip to retarget.' : `No clip named "${options.clip}"; the file has: ${has}.`;
    return { ok: false, diagnostics: [diagnostic('merge/unknown-clip', ['clips'], what)] };
  }
  const target = options.target ?? createBuiltinSkeleton();
  const r = retargetClip(source, result.skeleton, target);
  if (!r.ok) return r;
  const trace = traceClip(target, r.clip, { fps: options.fps ?? 30 });
  const summary: RetargetSummary = {
    clip: source.name,
    headHeightM: rounded(valueRange(trace.headY)),
    footHeightM: rounded(valueRange(trace.lowestSole)),
    hipsHeightM: rounded(valueRange(trace.hipsY)),
  };
  return { ok: true, summary, clip: r.clip, diagnostics: r.diagnostics };
}
