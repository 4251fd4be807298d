/**
 * BVH motion import: text in, a SkeletonDef and a ClipDef out, with diagnostics. The same
 * code runs in Node and in the browser (no DOM, no file system). Import-time code: allocates.
 *
 * Pipeline: size cap -> HIERARCHY (parse-hierarchy) -> MOTION (parse-motion) -> frame
 * detection (up axis, unit) -> skeleton (End Sites, root lift) -> humanoid map (mapHumanoid
 * from ../import) -> clip -> rest height from the motion.
 * Any error stops the pipeline and returns `ok: false` with every diagnostic found so far;
 * nothing half-imported is returned.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import { diagnostic, hasErrors, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { humanoidIndices, mapHumanoid } from '../import/index.ts';
import { plantedHeight, standRestAt } from './bvh-floor.ts';
import type { BvhDocument } from './bvh-document.ts';
import { detectBvhFrame } from './bvh-frame.ts';
import { utf8SizeOver, splitLines } from './bvh-text.ts';
import { buildBvhClip } from './bvh-to-clip.ts';
import { buildBvhSkeleton, toSkeletonDef, type BvhSkeleton, type EndSitePolicy } from './bvh-to-skeleton.ts';
import { parseHierarchy } from './parse-hierarchy.ts';
import { parseMotion } from './parse-motion.ts';

/** Default size cap: 64 MiB of text. */
export const DEFAULT_BVH_MAX_BYTES = 64 * 1024 * 1024;

/** Options for {@link importBvh}; every field is optional. */
export interface BvhImportOptions {
  /** Refuse text larger than this many UTF-8 bytes. Default {@link DEFAULT_BVH_MAX_BYTES}. */
  maxBytes?: number;
  /** The clip's name. Default 'bvh'. */
  name?: string;
  /** 'drop' (default): End Sites vanish; 'keep': they become leaf joints `<parent>_end`. */
  endSites?: EndSitePolicy;
  /** Metres per file unit, replacing the unit detection (e.g. 0.0254 for inches). */
  unitScale?: number;
  /** Whether the clip loops. Default false (motion capture rarely does). */
  loop?: boolean;
  /**
   * Stand the rest skeleton as high as the motion's planted feet (bvh-floor.ts), so that
   * retargeting anchors the legs at the right height. Default true; applies to roots whose
   * rest height the file leaves free (zero OFFSET, position channels).
   */
  standOnMotion?: boolean;
}

/** What {@link importBvh} gives. */
export type BvhResult =
  | {
    readonly ok: true;
    readonly skeleton: SkeletonDef;
    readonly clip: ClipDef;
    readonly fps: number;
    readonly nFrames: number;
    readonly diagnostics: readonly Diagnostic[];
  }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** Lifts the liftable roots' rest so the skeleton stands as its planted feet do in the clip. */
function standOnMotion(built: BvhSkeleton, skeleton: SkeletonDef, clip: ClipDef, diagnostics: Diagnostic[]): void {
  if (clip.t === undefined || built.liftableRoots.length === 0) return;
  const planted = plantedHeight(skeleton, clip, built.endSiteMask);
  if (planted === null) return;
  standRestAt(skeleton, built.liftableRoots, built.endSiteMask, planted.height);
  diagnostics.push(diagnostic('bvh/floor', ['motion'], `The rest skeleton stands with its lowest joint at y = ${planted.height.toFixed(3)} m, as high as in the ${planted.stillFrames} frames where it is planted (the floor is y = 0).`));
}

/** Parses the text into a BvhDocument, or the diagnostics that stopped it. */
export function parseBvh(text: string, maxBytes = DEFAULT_BVH_MAX_BYTES): { ok: true; doc: BvhDocument } | { ok: false; diagnostics: Diagnostic[] } {
  if (utf8SizeOver(text, maxBytes)) {
    return { ok: false, diagnostics: [diagnostic('bvh/too-large', [], `The BVH text is over the size cap of ${maxBytes} bytes (${text.length} characters).`)] };
  }
  const lines = splitLines(text);
  const hierarchy = parseHierarchy(lines);
  if (!hierarchy.ok) return { ok: false, diagnostics: [hierarchy.diagnostic] };
  if (hierarchy.motionLineIndex < 0) {
    return { ok: false, diagnostics: [diagnostic('bvh/missing-motion', ['line', lines.length], 'The hierarchy is not followed by a MOTION section.')] };
  }
  const motion = parseMotion(lines, hierarchy.motionLineIndex, hierarchy.nChannels);
  if (!motion.ok) return { ok: false, diagnostics: motion.diagnostics };
  return {
    ok: true,
    doc: { nodes: hierarchy.nodes, nChannels: hierarchy.nChannels, nFrames: motion.nFrames, frameTime: motion.frameTime, data: motion.data },
  };
}

/**
 * Imports a BVH file's text: its skeleton (metres, Y up, identity rest rotations, mapped
 * onto the canonical humanoid by joint name) and its motion as one clip. Never throws:
 * bad input comes back as `ok: false` with `bvh/...` diagnostics.
 */
export function importBvh(text: string, options: BvhImportOptions = {}): BvhResult {
  const parsed = parseBvh(text, options.maxBytes ?? DEFAULT_BVH_MAX_BYTES);
  if (!parsed.ok) return parsed;
  const doc = parsed.doc;
  const frame = detectBvhFrame(doc.nodes, options.unitScale);
  const built = buildBvhSkeleton(doc.nodes, frame, options.endSites ?? 'drop');
  // the project's one humanoid mapper: names (Daz/Poser, CMU, Mixamo, ...) checked by topology
  const bare = toSkeletonDef(built, {});
  const mapping = mapHumanoid(bare);
  const skeleton = toSkeletonDef(built, humanoidIndices(bare, mapping));
  const clip = buildBvhClip(doc, frame, built.nodeToJoint, built.jointNames, { name: options.name ?? 'bvh', loop: options.loop ?? false });
  const diagnostics: Diagnostic[] = [...frame.diagnostics, ...built.diagnostics];
  if (options.standOnMotion ?? true) standOnMotion(built, skeleton, clip, diagnostics);
  diagnostics.push(...mapping.diagnostics);
  if (!mapping.isHumanoid || mapping.missing.length > 0) {
    diagnostics.push(diagnostic('bvh/humanoid-unmapped', ['humanoid'], mapping.isHumanoid
      ? `No joint was found for these humanoid bones: ${mapping.missing.join(', ')}.`
      : `The skeleton is not a humanoid (${mapping.lacks.join('; ')}); no bones were mapped.`));
  }
  if (hasErrors(diagnostics)) return { ok: false, diagnostics };
  return { ok: true, skeleton, clip, fps: clip.fps, nFrames: clip.nFrames, diagnostics };
}
