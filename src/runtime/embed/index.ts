/**
 * The adapt-web runtime as a library (`npm run build:lib` -> dist/lib/adapt-web.js and its
 * type declarations): createWorld, the `<adapt-scene>` element (registered on import), the
 * Playwright hook, share links, and the scene document's schema and validation.
 */
import { defineAdaptScene } from './adapt-scene-element.ts';

export { createWorld, SceneInvalidError, type AdaptWorld, type CharacterHandle, type WorldEventName, type WorldOptions, type WorldResources } from './runtime.ts';
export type { RuntimeMode, SimNotice } from './protocol.ts';
export { AdaptSceneElement, defineAdaptScene } from './adapt-scene-element.ts';
export { installTestHook, type EmbeddedTestHook } from './test-hook.ts';
export { isTestMode, type AdaptTestHook } from '../test-hook.ts';
export { decodeSceneLink, encodeSceneLink, sceneLinkUrl, MAX_SCENE_BYTES } from '../links/index.ts';
export { SCENE_SCHEMA_VERSION, SceneDocumentSchema, validateSceneDocument, type SceneDocument, type SceneDocumentInput } from '../scene/index.ts';
export { jsonPath, type Diagnostic } from '../../core/diagnostics/index.ts';

defineAdaptScene();
