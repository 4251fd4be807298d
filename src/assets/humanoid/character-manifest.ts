/**
 * The manifest `npm run assets` writes beside the GLBs (public/assets/characters/
 * manifest.json): which built-in characters exist, their files, heights and clips. A page
 * fetches it and parses it with {@link CharacterManifestSchema} before trusting it.
 */
import { z } from '../../core/zod.ts';

/** Current schema version of the character manifest. */
export const CHARACTER_MANIFEST_VERSION = 1;

/** One character in the manifest. */
export const CharacterEntrySchema = z.strictObject({
  id: z.string().min(1),
  /** File name relative to the manifest. */
  file: z.string().min(1),
  /** Standing height in metres. */
  height: z.number().positive(),
  build: z.number().positive(),
  joints: z.number().int().positive(),
  vertices: z.number().int().positive(),
  triangles: z.number().int().positive(),
  /** GLB size in bytes. */
  bytes: z.number().int().positive(),
  /** Names of the GLB's animations, in file order. */
  clips: z.array(z.string()),
});

/** The character manifest document. */
export const CharacterManifestSchema = z.strictObject({
  kind: z.literal('adapt-character-manifest'),
  schemaVersion: z.literal(CHARACTER_MANIFEST_VERSION),
  characters: z.array(CharacterEntrySchema),
});

/** One character in the manifest (see {@link CharacterEntrySchema}). */
export type CharacterEntry = z.infer<typeof CharacterEntrySchema>;

/** The character manifest (see {@link CharacterManifestSchema}). */
export type CharacterManifest = z.infer<typeof CharacterManifestSchema>;

/** A manifest listing `characters` in the given order. */
export function createCharacterManifest(characters: readonly CharacterEntry[]): CharacterManifest {
  return { kind: 'adapt-character-manifest', schemaVersion: CHARACTER_MANIFEST_VERSION, characters: [...characters] };
}

/** The manifest as the file holds it: two-space JSON and a final newline (stable bytes). */
export function serializeCharacterManifest(manifest: CharacterManifest): string {
  return `${JSON.stringify(manifest, null, 2)}\n`;
}
