/**
 * The MOTION section of a BVH file: `Frames: n`, `Frame Time: s`, then one line of channel
 * values per frame. Nothing is allocated from the declared frame count (a file may claim a
 * billion frames): the data array is sized from the lines actually present, and only when
 * they could hold it. Import-time code: allocates.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { parseStrictNumber } from './bvh-text.ts';

/** Most per-frame problems reported before the reader stops listing them. */
const MAX_FRAME_DIAGNOSTICS = 5;

/** What {@link parseMotion} gives. Layout of `data`: frame k, channel c at `k * nChannels + c`. */
export type MotionResult =
  | { readonly ok: true; readonly nFrames: number; readonly frameTime: number; readonly data: Float64Array }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

/** The index of the next non-blank line at or after `from`, or -1. */
function nextNonBlank(lines: readonly string[], from: number): number {
  for (let i = from; i < lines.length; i++) if (lines[i].trim().length > 0) return i;
  return -1;
}

/** Reads one header line (`Frames: 12`, `Frame Time: 0.0333`) into its value token. */
function headerValue(lines: readonly string[], index: number, pattern: RegExp): string | null {
  if (index < 0) return null;
  const m = pattern.exec(lines[index].trim());
  return m ? m[1] : null;
}

/**
 * Parses the MOTION section that starts after line `motionLineIndex` (the MOTION keyword's
 * line, 0-based) for a hierarchy of `nChannels` channels.
 */
export function parseMotion(lines: readonly string[], motionLineIndex: number, nChannels: number): MotionResult {
  const fail = (d: Diagnostic): MotionResult => ({ ok: false, diagnostics: [d] });
  const framesIndex = nextNonBlank(lines, motionLineIndex + 1);
  const framesToken = headerValue(lines, framesIndex, /^frames\s*:?\s*(\S+)$/i);
  const framesLine = framesIndex >= 0 ? framesIndex + 1 : lines.length;
  if (framesToken === null) return fail(diagnostic('bvh/bad-frame-header', ['line', framesLine], `Expected "Frames: <count>" after MOTION (line ${framesLine}).`));
  const declared = parseStrictNumber(framesToken);
  if (declared === null) return fail(diagnostic('bvh/not-a-number', ['line', framesLine], `The frame count on line ${framesLine} is "${framesToken}", not a number.`));
  if (!Number.isInteger(declared) || declared < 0) return fail(diagnostic('bvh/bad-frame-header', ['line', framesLine], `The frame count on line ${framesLine} is ${declared}, not a whole number.`));
  if (declared === 0) return fail(diagnostic('bvh/no-frames', ['line', framesLine], 'The MOTION section declares 0 frames.'));

  const timeIndex = nextNonBlank(lines, framesIndex + 1);
  const timeToken = headerValue(lines, timeIndex, /^frame\s*time\s*:?\s*(\S+)$/i);
  const timeLine = timeIndex >= 0 ? timeIndex + 1 : lines.length;
  if (timeToken === null) return fail(diagnostic('bvh/bad-frame-header', ['line', timeLine], `Expected "Frame Time: <seconds>" after the frame count (line ${timeLine}).`));
  const frameTime = parseStrictNumber(timeToken);
  if (frameTime === null) return fail(diagnostic('bvh/not-a-number', ['line', timeLine], `The frame time on line ${timeLine} is "${timeToken}", not a number.`));
  if (!(frameTime > 0)) return fail(diagnostic('bvh/bad-frame-time', ['line', timeLine], `The frame time on line ${timeLine} is ${frameTime} s; it must be positive.`));

  // The data lines: every non-blank line after Frame Time is one frame.
  const first = timeIndex + 1;
  let nLines = 0;
  for (let i = first; i < lines.length; i++) if (lines[i].trim().length > 0) nLines++;
  // Each value takes at least two characters (a digit and a separator), so more values than
  // that cannot be there: then some line is short, and the loop below will say which.
  let remaining = 0;
  for (let i = first; i < lines.length; i++) remaining += lines[i].length + 1;
  const nValues = nLines * nChannels;
  const data = nValues <= remaining / 2 + nChannels ? new Float64Array(nValues) : null;

  const diagnostics: Diagnostic[] = [];
  let k = 0;
  for (let i = first; i < lines.length && diagnostics.length < MAX_FRAME_DIAGNOSTICS; i++) {
    const trimmed = lines[i].trim();
    if (trimmed.length === 0) continue;
    const values = trimmed.split(/\s+/);
    if (values.length !== nChannels) {
      diagnostics.push(diagnostic('bvh/channel-count', ['frames', k], `Frame ${k} (line ${i + 1}) has ${values.length} values; the hierarchy has ${nChannels} channels.`));
    } else {
      for (let c = 0; c < nChannels; c++) {
        const v = parseStrictNumber(values[c]);
        if (v === null) {
          diagnostics.push(diagnostic('bvh/not-a-number', ['frames', k, c], `Value ${c} of frame ${k} (line ${i + 1}) is "${values[c]}", not a number.`));
          break;
        }
        if (data) data[k * nChannels + c] = v;
      }
    }
    k++;
  }
  if (nLines !== declared && diagnostics.length < MAX_FRAME_DIAGNOSTICS) {
    diagnostics.push(diagnostic('bvh/frame-count', ['frames'], `The Frames line (line ${framesLine}) declares ${declared} frames; the file holds ${nLines}.`));
  }
  if (diagnostics.length > 0) return { ok: false, diagnostics };
  if (data === null) {
    // Unreachable in practice (a short line is always found above); kept so no path returns garbage.
    return fail(diagnostic('bvh/channel-count', ['frames'], 'The frames hold fewer values than the hierarchy has channels.'));
  }
  return { ok: true, nFrames: nLines, frameTime, data };
}
