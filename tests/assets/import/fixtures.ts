/**
 * The shared real-world fixtures (../shared/fixtures, read-only, never copied into the
 * project) for import tests: where they are, whether they are there, and their bytes.
 */
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

/** The fixture folder, resolved from the project root. */
export const FIXTURE_DIR = resolve(process.cwd(), '../shared/fixtures');

/** True when the fixture folder exists; when it does not, say so once. */
export const HAS_FIXTURES = existsSync(FIXTURE_DIR);
if (!HAS_FIXTURES) console.warn(`[import tests] ${FIXTURE_DIR} is absent: the fixture tests are skipped.`);

/** Bytes of a fixture file, by its path inside the fixture folder. */
export function readFixture(relative: string): Uint8Array {
  return new Uint8Array(readFileSync(resolve(FIXTURE_DIR, relative)));
}
