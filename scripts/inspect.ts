// npm run inspect -- <file> [--clip NAME] [--json] [--retarget builtin]
// Imports a character or motion file (.glb .gltf .vrm .vrma .bvh .fbx) the way the app does
// and prints what came out: the joints, the humanoid mapping, what stayed unmapped, the
// standing height and the clips with their durations. --retarget builtin retargets the clip
// (--clip, else the first) onto the built-in humanoid and adds, sampled at 30 Hz, the range
// of its head, lowest-foot and hips heights in metres. --json prints one JSON object instead:
//   {"joints":43,"humanoid":{"hips":"Body",...},"unmapped":[...],"heightM":1.75,"clips":[{"name":"Walking","durationS":0.958,...}],
//    "retarget":{"clip":"Walking","headHeightM":[min,max],"footHeightM":[min,max],"hipsHeightM":[min,max]}}
// Exit codes: 0 imported, 1 the import (or the retarget) failed (its diagnostics are printed), 2 bad usage.
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { createBuiltinSkeleton } from '../src/assets/humanoid/index.ts';
import { buildInspectReport, type ImportResult, type ImportSuccess, type InspectReport } from '../src/assets/import/index.ts';
import { fileExtension, importFile, IMPORT_EXTENSIONS, summarizeRetarget, type RetargetSummary } from '../src/assets/merge/index.ts';
import type { Diagnostic } from '../src/core/diagnostics/index.ts';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { clip: { type: 'string' }, json: { type: 'boolean', default: false }, retarget: { type: 'string' } },
});
const file = positionals[0];
if (!file) {
  console.error('usage: npm run inspect -- <file.glb|.gltf|.vrm|.vrma|.bvh|.fbx> [--clip NAME] [--json] [--retarget builtin]');
  process.exit(2);
}

async function load(path: string): Promise<ImportResult | string> {
  const ext = fileExtension(path);
  if (!(IMPORT_EXTENSIONS as readonly string[]).includes(ext)) {
    return `Unsupported file type "${ext || '(none)'}": expected ${IMPORT_EXTENSIONS.join(', ')}.`;
  }
  const fileName = path.split(/[\\/]/).pop() ?? path;
  return importFile(new Uint8Array(readFileSync(path)), fileName);
}

/**
 * `--retarget builtin`: the clip (--clip, else the first) retargeted onto the built-in
 * humanoid and sampled at 30 Hz; fills `report.retarget` with the ranges of the head, lowest
 * foot and hips heights. Returns an error message, or null.
 */
function retargetStep(result: ImportSuccess, report: InspectReport, target: string | undefined, clip: string | undefined): string | null {
  if (target === undefined) return null;
  if (target !== 'builtin') return `--retarget ${target}: the only target is "builtin" (the built-in humanoid).`;
  const r = summarizeRetarget(result, { clip, target: createBuiltinSkeleton() });
  if (!r.ok) return `--retarget builtin: ${r.diagnostics.map((d) => `${d.code}: ${d.message}`).join(' ')}`;
  report.retarget = r.summary;
  return null;
}

function formatDiagnostic(d: Diagnostic): string {
  return `  ${d.severity.padEnd(7)} ${d.code}: ${d.message}`;
}

function printText(path: string, r: ImportSuccess, report: InspectReport): void {
  const s = r.skeleton, m = r.mapping, rep = r.report;
  const boneOf = new Map<string, string>();
  for (const [bone, joint] of Object.entries(m.bones)) boneOf.set(joint as string, `${bone} (${m.method[bone as keyof typeof m.method]})`);
  console.log(`${path}: ${rep.format}, ${s.jointNames.length} joints, ${m.isHumanoid ? `humanoid, mapping confidence ${m.confidence}` : 'not a humanoid'}`);
  const height = rep.rescaled ? `${rep.heightM.toFixed(3)} m (rescaled from ${rep.originalHeight.toPrecision(4)} file units)` : `${rep.heightM.toFixed(3)} m`;
  const arms = Number.isNaN(rep.armAngleDeg) ? '' : `, arms ${rep.armAngleDeg.toFixed(0)} deg below horizontal`;
  console.log(`standing height ${height}; up was ${rep.upAxis} (skeleton frame ${rep.sourceUpAxis}), facing ${rep.forwardAxis} (from ${rep.facingFrom}); rest ${rep.restPose}${arms}`);
  console.log('joints:');
  const depth = new Int32Array(s.parents.length);
  for (let j = 0; j < s.parents.length; j++) {
    depth[j] = s.parents[j] >= 0 ? depth[s.parents[j]] + 1 : 0;
    const bone = boneOf.get(s.jointNames[j]);
    console.log(`  ${String(j).padStart(3)} ${'  '.repeat(depth[j])}${s.jointNames[j]}${bone ? `  -> ${bone}` : ''}`);
  }
  console.log(`unmapped (${m.unmapped.length}): ${m.unmapped.join(', ') || 'none'}`);
  console.log(`missing core bones: ${m.missing.join(', ') || 'none'}`);
  console.log(`lacks: ${m.lacks.join(', ') || 'nothing'}`);
  console.log(`clips (${report.clips.length}):`);
  for (const c of report.clips) {
    console.log(`  ${c.name.padEnd(16)} ${c.durationS.toFixed(3).padStart(8)} s  ${String(c.frames).padStart(5)} frames @ ${c.fps} Hz  ${c.joints} joints  ${c.loop ? 'loops' : 'once'}`);
  }
  const rt = report.retarget as RetargetSummary | undefined;
  if (rt) {
    const range = (v: readonly [number, number]): string => `${v[0].toFixed(3)} .. ${v[1].toFixed(3)} m`;
    console.log(`retargeted onto the built-in humanoid: ${rt.clip}, sampled at 30 Hz`);
    console.log(`  head ${range(rt.headHeightM)}, lowest foot ${range(rt.footHeightM)}, hips ${range(rt.hipsHeightM)}`);
  }
  if (r.diagnostics.length > 0) {
    console.log('diagnostics:');
    for (const d of r.diagnostics) console.log(formatDiagnostic(d));
  }
}

const result = await load(file);
if (typeof result === 'string') {
  console.error(result);
  process.exit(1);
}
if (!result.ok) {
  if (values.json) console.log(JSON.stringify({ ok: false, diagnostics: result.diagnostics }));
  else {
    console.error(`${file}: import failed`);
    for (const d of result.diagnostics) console.error(formatDiagnostic(d));
  }
  process.exit(1);
}
const report = buildInspectReport(result, { clip: values.clip });
if (values.clip !== undefined && report.clips.length === 0) {
  console.error(`No clip named "${values.clip}"; the file has: ${result.clips.map((c) => c.name).join(', ') || 'no clips'}.`);
  process.exit(2);
}
const retargetError = retargetStep(result, report, values.retarget, values.clip);
if (retargetError) {
  console.error(retargetError);
  process.exit(1);
}
if (values.json) {
  console.log(JSON.stringify(report));
} else {
  printText(file, result, report);
}
