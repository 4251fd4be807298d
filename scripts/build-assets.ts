// Writes the built-in characters (npm run assets): public/assets/characters/<variant>.glb
// for every built-in variant and manifest.json listing them. Deterministic: running it twice
// gives identical bytes, and tests/assets/humanoid/assets.test.ts checks the committed files.
//   node --import tsx scripts/build-assets.ts [--out DIR]
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { BUILTIN_VARIANTS, buildVariantAsset, createCharacterManifest, serializeCharacterManifest, type CharacterEntry } from '../src/assets/index.ts';

/** Where the committed character files live, relative to the project root. */
const CHARACTERS_DIR = 'public/assets/characters';

const { values } = parseArgs({ options: { out: { type: 'string', default: CHARACTERS_DIR } } });
const outDir = values.out;
await mkdir(outDir, { recursive: true });
const entries: CharacterEntry[] = [];
for (const variant of BUILTIN_VARIANTS) {
  const { glb, entry } = await buildVariantAsset(variant);
  await writeFile(join(outDir, entry.file), glb);
  entries.push(entry);
  console.log(`${entry.file}: ${entry.height.toFixed(2)} m, ${entry.joints} joints, ${entry.vertices} vertices, ${entry.triangles} triangles, ${entry.clips.length} clips, ${(entry.bytes / 1024).toFixed(1)} KiB`);
}
await writeFile(join(outDir, 'manifest.json'), serializeCharacterManifest(createCharacterManifest(entries)));
console.log(`${join(outDir, 'manifest.json')}: ${entries.length} characters`);
