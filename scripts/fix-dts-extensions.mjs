// After `tsc -p tsconfig.lib.json` (npm run build:lib): the declarations keep the sources'
// relative `.ts` import specifiers; rewrite them to `.js`, which every TypeScript setup
// resolves to the `.d.ts` beside it.
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const root = process.argv[2] ?? 'dist/lib/types';
let files = 0;
for (const entry of readdirSync(root, { recursive: true, encoding: 'utf8' })) {
  if (!entry.endsWith('.d.ts')) continue;
  const path = join(root, entry);
  const text = readFileSync(path, 'utf8');
  const fixed = text.replace(/(from\s+|import\(\s*)(['"])(\.{1,2}\/[^'"]*?)\.ts\2/g, '$1$2$3.js$2');
  if (fixed !== text) { writeFileSync(path, fixed); files++; }
}
console.log(`${root}: .ts specifiers rewritten in ${files} declaration files`);
