/**
 * One character's clip library from several files: Mixamo gives one download per
 * animation, each a clip-only file (or a whole character) with its own copy of the rig.
 * Clips of a file whose skeleton is the character's are taken as they are; clips of any
 * other humanoid are retargeted onto the character's skeleton by the humanoid mapping. A
 * name already taken is renamed (`Walk`, `Walk 2`, ...). Files that failed to import, bring
 * no clips or do not map as a humanoid are left out, each with a diagnostic that names it.
 * Bake-time code.
 */
import type { ImportResult } from '../import/index.ts';
import { retargetClip } from '../retarget/index.ts';
import type { ClipDef } from '../../core/clip/index.ts';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';

/** The character the clips are merged onto: its skeleton and the clips it already has. */
export interface MergeBase {
  readonly skeleton: SkeletonDef;
  /** Clips already in the library (kept first, their names taken). Default none. */
  readonly clips?: readonly ClipDef[];
}

/** Options for {@link mergeClipLibraries}. */
export interface MergeOptions {
  /** A name per file (same order), for diagnostics; default `file 1`, `file 2`, ... */
  fileNames?: readonly string[];
  /** Rest positions closer than this (metres) count as the same skeleton. Default 1e-4. */
  sameSkeletonToleranceM?: number;
}

/** The merged library: base clips first, then each file's clips in file order. */
export interface MergeResult {
  readonly clips: ClipDef[];
  readonly diagnostics: Diagnostic[];
}

/**
 * True when `a` and `b` are the same skeleton: the same joint names and parents, rest
 * translations within `toleranceM` and rest rotations within about 0.01 degree.
 */
export function isSameSkeleton(a: SkeletonDef, b: SkeletonDef, toleranceM = 1e-4): boolean {
  const n = a.parents.length;
  if (b.parents.length !== n) return false;
  for (let j = 0; j < n; j++) {
    if (a.jointNames[j] !== b.jointNames[j] || a.parents[j] !== b.parents[j]) return false;
    for (let e = 0; e < 3; e++) if (Math.abs(a.restT[3 * j + e] - b.restT[3 * j + e]) > toleranceM) return false;
    const d = a.restR[4 * j] * b.restR[4 * j] + a.restR[4 * j + 1] * b.restR[4 * j + 1] + a.restR[4 * j + 2] * b.restR[4 * j + 2] + a.restR[4 * j + 3] * b.restR[4 * j + 3];
    if (Math.abs(d) < 1 - 1e-8) return false;
  }
  return true;
}

/** `name`, or `name 2`, `name 3`, ... : the first not in `taken`. */
function freeName(name: string, taken: ReadonlySet<string>): string {
  if (!taken.has(name)) return name;
  for (let i = 2; ; i++) if (!taken.has(`${name} ${i}`)) return `${name} ${i}`;
}

/** The clips of one file on the base skeleton, or why there are none. */
function clipsOnBase(base: SkeletonDef, file: ImportResult, label: string, path: (string | number)[], tolerance: number, diagnostics: Diagnostic[]): ClipDef[] {
  if (!file.ok) {
    const why = file.diagnostics.find((d) => d.severity === 'error') ?? file.diagnostics[0];
    diagnostics.push(diagnostic('merge/file-failed', path, `${label} could not be imported${why ? ` (${why.code}: ${why.message})` : ''}; its clips were left out.`));
    return [];
  }
  if (file.clips.length === 0) {
    diagnostics.push(diagnostic('merge/no-clips', path, `${label} has no clips.`));
    return [];
  }
  if (isSameSkeleton(file.skeleton, base, tolerance)) return file.clips;
  if (file.skeleton.humanoid.hips === undefined || base.humanoid.hips === undefined) {
    const which = base.humanoid.hips === undefined ? 'the character\'s skeleton maps no humanoid hips' : `its skeleton does not map as a humanoid (${file.mapping.lacks.join(', ') || 'no hips'})`;
    diagnostics.push(diagnostic('merge/not-humanoid', path, `${label}: ${which}, so its ${file.clips.length} clip(s) cannot be retargeted onto the character; left out.`));
    return [];
  }
  const out: ClipDef[] = [];
  for (const clip of file.clips) {
    const r = retargetClip(clip, file.skeleton, base);
    if (r.ok) { out.push(r.clip); continue; }
    diagnostics.push(diagnostic('merge/clip-failed', [...path, 'clips', clip.name], `${label}: clip "${clip.name}" could not be retargeted (${r.diagnostics.map((d) => d.message).join(' ')}); left out.`));
  }
  if (out.length > 0) diagnostics.push(diagnostic('merge/retargeted', path, `${label}: ${out.length} clip(s) retargeted onto the character's skeleton by the humanoid mapping.`));
  return out;
}

/**
 * Merges the clips of `files` (each an import result, in order) into one library on
 * `base.skeleton`: clips of the same skeleton as they are, clips of other humanoids
 * retargeted, duplicate names renamed. Never throws; what was left out and why is in the
 * diagnostics (path `['files', i]`).
 */
export function mergeClipLibraries(base: MergeBase, files: readonly ImportResult[], options: MergeOptions = {}): MergeResult {
  const clips: ClipDef[] = [];
  const diagnostics: Diagnostic[] = [];
  const taken = new Set<string>();
  for (const c of base.clips ?? []) {
    const name = freeName(c.name, taken);
    taken.add(name);
    clips.push(name === c.name ? c : { ...c, name });
  }
  const tolerance = options.sameSkeletonToleranceM ?? 1e-4;
  files.forEach((file, i) => {
    const label = options.fileNames?.[i] ? `"${options.fileNames[i]}"` : `file ${i + 1}`;
    const path = ['files', i];
    for (const clip of clipsOnBase(base.skeleton, file, label, path, tolerance, diagnostics)) {
      const name = freeName(clip.name, taken);
      taken.add(name);
      if (name !== clip.name) diagnostics.push(diagnostic('merge/clip-renamed', [...path, 'clips', clip.name], `${label}: clip "${clip.name}" was renamed "${name}" (the name was taken).`));
      clips.push(name === clip.name ? clip : { ...clip, name });
    }
  });
  return { clips, diagnostics };
}
