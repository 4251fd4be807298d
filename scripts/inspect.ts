// npm run inspect -- <file> [--clip NAME] [--json] [--retarget builtin]
// Imports a character or motion file (.glb .gltf .vrm .vrma .bvh) the way the app does and
// prints what came out: the joints, the humanoid mapping, what stayed unmapped, the standing
// height and the clips with their durations. --json prints one JSON object instead:
//   {"joints":43,"humanoid":{"hips":"Body",...},"unmapped":[...],"heightM":1.75,"clips":[{"name":"Walking","durationS":0.958,...}],...}
// Exit codes: 0 imported, 1 the import failed (its diagnostics are printed), 2 bad usage.
import { readFileSync } from 'node:fs';
import { extname } from 'node:path';
import { parseArgs } from 'node:util';
import { importBvh } from '../src/assets/bvh/index.ts';
import {
  buildInspectReport, humanoidIndices, importGltf, importVrma, mapHumanoid, standingHeight,
  type ImportResult, type ImportSuccess, type InspectReport,
} from '../src/assets/import/index.ts';
import type { Diagnostic } from '../src/core/diagnostics/index.ts';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { clip: { type: 'string' }, json: { type: 'boolean', default: false }, retarget: { type: 'string' } },
});
const file = positionals[0];
if (!file) {
  console.error('usage: npm run inspect -- <file.glb|.gltf|.vrm|.vrma|.bvh> [--clip NAME] [--json] [--retarget builtin]');
  process.exit(2);
}

/** A BVH import shaped like a glTF one, so that one report covers both. */
function bvhAsImport(text: string, name: string): ImportResult {
  const r = importBvh(text, { name });
  if (!r.ok) return { ok: false, diagnostics: [...r.diagnostics] };
  const mapping = mapHumanoid(r.skeleton);
  const skeleton = { ...r.skeleton, humanoid: humanoidIndices(r.skeleton, mapping) };
  const height = standingHeight(skeleton, mapping);
  return {
    ok: true, skeleton, clips: [r.clip], mapping,
    report: {
      format: 'bvh', heightM: height, originalHeight: height, rescaled: false, scale: 1, units: 'm', upAxis: '+Y',
      correction: { rotation: [0, 0, 0, 1], scale: 1, offset: [0, 0, 0] },
      sourceUpAxis: '+Y', forwardAxis: '+Z', facingFrom: 'default', armAngleDeg: NaN, restPose: 'unknown',
      lacks: mapping.lacks, nJoints: skeleton.jointNames.length,
    },
    diagnostics: [...r.diagnostics, ...mapping.diagnostics],
  };
}

async function load(path: string): Promise<ImportResult | string> {
  const ext = extname(path).toLowerCase();
  const bytes = new Uint8Array(readFileSync(path));
  const fileName = path.split(/[\\/]/).pop() ?? path;
  switch (ext) {
    case '.glb': case '.gltf': case '.vrm': return importGltf(bytes, { fileName });
    case '.vrma': return importVrma(bytes, { fileName });
    case '.bvh': return bvhAsImport(new TextDecoder().decode(bytes), fileName.replace(/\.bvh$/i, ''));
    case '.fbx': return 'FBX is not supported by this importer yet (convert it to .glb, e.g. with Blender or FBX2glTF).';
    default: return `Unsupported file type "${ext || '(none)'}": expected .glb, .gltf, .vrm, .vrma or .bvh.`;
  }
}

// ---------------------------------------------------------------------------------------------
// RETARGET HOOK (`--retarget builtin`): the retargeting step fills `report.retarget` with
// {clip, headHeightM: [min, max], footHeightM: [min, max], hipsHeightM: [min, max]} for the
// clip (--clip, else the first) retargeted onto the built-in humanoid, sampled at 30 Hz.
// Until it is wired in here, the option is accepted and says so.
// ---------------------------------------------------------------------------------------------
function retargetHook(_result: ImportSuccess, _report: InspectReport, target: string | undefined): string | null {
  if (target === undefined) return null;
  return `--retarget ${target}: retargeting is not wired into inspect yet.`;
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
const retargetNote = retargetHook(result, report, values.retarget);
if (values.json) {
  console.log(JSON.stringify(report));
} else {
  printText(file, result, report);
}
if (retargetNote) console.error(retargetNote);
