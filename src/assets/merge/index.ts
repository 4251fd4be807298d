/**
 * Any supported file by its extension, one character's clip library from many files, and
 * the measurements of a clip on a skeleton (what `npm run inspect -- --retarget` reports).
 */
export { importFile, importBvhFile, fileExtension, IMPORT_EXTENSIONS } from './import-file.ts';
export { mergeClipLibraries, isSameSkeleton, type MergeBase, type MergeOptions, type MergeResult } from './merge-clip-libraries.ts';
export { summarizeRetarget, type RetargetSummary, type RetargetSummaryOptions, type RetargetSummaryResult } from './retarget-summary.ts';
export { traceClip, valueRange, type ClipTrace, type TraceOptions } from './clip-trace.ts';
