/**
 * Version 1 -> 2. Version 1 held only the world (seed, characterTypes, characters,
 * environment); version 2 adds behavior (character tags and personal trees, smartObjects,
 * props, trees, events, triggers) and the camera, all optional. So the migration only
 * changes the version: every version 1 field means the same in version 2.
 */
import type { JsonObject } from './index.ts';

export function migrateV1ToV2(doc: JsonObject): JsonObject {
  return { ...doc, schemaVersion: 2 };
}
