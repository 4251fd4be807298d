/**
 * The report `npm run inspect` prints, as plain data: joints, humanoid mapping, what stayed
 * unmapped, standing height and clips with durations. A pure function of an import result,
 * so the script and the tests share it. The `retarget` field is added by the retargeting step.
 */
import { clipDuration } from '../../core/clip/index.ts';
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';
import type { ImportSuccess, MappingMethod } from './types.ts';

/** One clip in the report. */
export interface InspectClip {
  readonly name: string;
  readonly durationS: number;
  readonly fps: number;
  readonly frames: number;
  readonly joints: number;
  readonly loop: boolean;
}

/** What `npm run inspect -- <file> --json` prints. */
export interface InspectReport {
  readonly joints: number;
  readonly humanoid: Partial<Record<HumanoidBoneName, string>>;
  readonly method: Partial<Record<HumanoidBoneName, MappingMethod>>;
  readonly unmapped: readonly string[];
  readonly missing: readonly string[];
  readonly lacks: readonly string[];
  readonly confidence: number;
  readonly isHumanoid: boolean;
  readonly heightM: number;
  readonly rescaled: boolean;
  readonly originalHeight: number;
  readonly upAxis: string;
  readonly restPose: string;
  readonly clips: readonly InspectClip[];
  /** Filled by the retargeting step (`--retarget builtin`). */
  retarget?: unknown;
}

const round = (v: number, digits: number): number => Math.round(v * 10 ** digits) / 10 ** digits;

/** Builds the report; `clip` keeps only the clip of that name. */
export function buildInspectReport(result: ImportSuccess, options: { clip?: string } = {}): InspectReport {
  const clips = result.clips
    .filter((c) => options.clip === undefined || c.name === options.clip)
    .map((c) => ({ name: c.name, durationS: round(clipDuration(c), 3), fps: round(c.fps, 3), frames: c.nFrames, joints: c.joints.length, loop: c.loop }));
  const m = result.mapping, r = result.report;
  return {
    joints: result.skeleton.jointNames.length,
    humanoid: m.bones, method: m.method, unmapped: m.unmapped, missing: m.missing, lacks: m.lacks,
    confidence: m.confidence, isHumanoid: m.isHumanoid,
    heightM: round(r.heightM, 3), rescaled: r.rescaled, originalHeight: round(r.originalHeight, 4),
    upAxis: r.upAxis, restPose: r.restPose, clips,
  };
}
