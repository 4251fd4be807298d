/**
 * The shared real-world fixtures (../shared/fixtures, read-only, never copied into the
 * project) for the integration tests, imported through `importFile` as the app does.
 */
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { importFile } from '../../../src/assets/merge/index.ts';
import type { ImportSuccess } from '../../../src/assets/import/index.ts';

/** The fixture folder, resolved from the project root. */
export const FIXTURE_DIR = path.resolve(process.cwd(), '../shared/fixtures');

/** True when the fixture folder exists; when it does not, say so once. */
export const HAS_FIXTURES = existsSync(FIXTURE_DIR);
if (!HAS_FIXTURES) console.warn(`[integration tests] ${FIXTURE_DIR} is absent: the fixture tests are skipped.`);

/** Imports a fixture by its path inside the fixture folder; throws when the import fails. */
export async function loadFixture(relative: string): Promise<ImportSuccess> {
  const r = await importFile(new Uint8Array(readFileSync(path.resolve(FIXTURE_DIR, relative))), path.basename(relative));
  if (!r.ok) throw new Error(`${relative}: ${r.diagnostics.map((d) => `${d.code}: ${d.message}`).join('; ')}`);
  return r;
}
