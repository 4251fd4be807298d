// Writes the example scenes of public/assets/scenes (npm run scenes): self-contained scene
// documents (version 2) built from the default character type and the behavior library of
// public/assets, so the files never drift from them. Deterministic: running it twice gives
// identical bytes; tests/runtime/scene/example-scenes.test.ts checks the committed files.
//   node --import tsx scripts/build-scenes.ts [--check]
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { exampleScenes } from '../src/runtime/scene/examples.ts';

const { values } = parseArgs({ options: { check: { type: 'boolean', default: false } } });
const read = (path: string): unknown => JSON.parse(readFileSync(path, 'utf8'));
const library = (names: readonly string[]) => names.map((n) => read(`public/assets/behavior/trees/${n}.json`));
const scenes = exampleScenes({
  characterType: read('public/assets/character-types/default.json'),
  trees: library,
  event: (name) => read(`public/assets/behavior/events/${name}.json`),
});
let stale = 0;
for (const [name, doc] of Object.entries(scenes)) {
  const path = `public/assets/scenes/${name}.json`;
  const text = `${JSON.stringify(doc, null, 1)}\n`;
  if (values.check) {
    let old = '';
    try { old = readFileSync(path, 'utf8'); } catch { /* missing */ }
    if (old !== text) { console.error(`${path} is not what scripts/build-scenes.ts writes`); stale++; }
  } else {
    writeFileSync(path, text);
    console.log(`${path}: ${(text.length / 1024).toFixed(1)} KiB`);
  }
}
process.exitCode = stale > 0 ? 1 : 0;
