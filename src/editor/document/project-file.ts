/**
 * Project files: a scene and the local-only assets it uses, in one zip (fflate), so imported
 * files travel with it. Layout: `scene.json` (serializeScene's text) and `assets/<name>` for
 * each asset, the name a scene's `asset:<name>` URLs use. Saving is deterministic (fixed
 * entry times, assets in name order). Opening refuses a file that is not a zip, one over
 * MAX_PROJECT_BYTES, one without scene.json or with an unsafe asset name
 * (`editor/project-file`); scene.json then opens as a scene file does (open-scene.ts). Other
 * entries are ignored.
 */
import { unzipSync, zipSync, type UnzipFileInfo, type Zippable } from 'fflate';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { SceneDocument, SceneValidationOptions } from '../../runtime/scene/index.ts';
import { openText } from './open-scene.ts';
import { serializeScene } from './serialize.ts';

/** The scene's entry in a project file. */
export const PROJECT_SCENE_ENTRY = 'scene.json';
/** The folder of the assets in a project file. */
export const PROJECT_ASSETS_FOLDER = 'assets/';
/** The most a project may hold, in uncompressed bytes (all entries together). */
export const MAX_PROJECT_BYTES = 512 * 1024 * 1024;

/** Entry times: fixed, so the same project gives the same bytes (local time, as zip keeps it). */
const ENTRY_TIME = new Date(2000, 0, 1, 0, 0, 0);

/**
 * Whether a name can be an asset's: 1 to 255 characters, `/`-separated parts none of which
 * is empty, `.` or `..`, no backslash and no control characters.
 */
export function isAssetName(name: string): boolean {
  // eslint-disable-next-line no-control-regex
  if (name.length === 0 || name.length > 255 || name.includes('\\') || /[\u0000-\u001f\u007f]/.test(name)) return false;
  return name.split('/').every((part) => part !== '' && part !== '.' && part !== '..');
}

/** The project file's bytes: the scene's text and every asset. Throws on an unsafe asset name. */
export function saveProject(doc: unknown, assets: ReadonlyMap<string, Uint8Array>): Uint8Array {
  const files: Zippable = { [PROJECT_SCENE_ENTRY]: new TextEncoder().encode(serializeScene(doc)) };
  for (const name of [...assets.keys()].sort()) {
    if (!isAssetName(name)) throw new Error(`[editor] "${name}" cannot be an asset name in a project file`);
    files[PROJECT_ASSETS_FOLDER + name] = assets.get(name) as Uint8Array;
  }
  return zipSync(files, { level: 6, mtime: ENTRY_TIME });
}

/** The outcome of opening a project file. */
export type ProjectOpenResult =
  | {
    readonly ok: true;
    readonly doc: SceneDocument;
    readonly name: string;
    /** The assets by name (`assets/<name>` in the zip). */
    readonly assets: Map<string, Uint8Array>;
    readonly diagnostics: readonly Diagnostic[];
    readonly migratedFrom?: number;
  }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

const refuse = (message: string, path: (string | number)[] = []): ProjectOpenResult =>
  ({ ok: false, diagnostics: [diagnostic('editor/project-file', path, message)] });

/** The zip's entries that matter (scene.json and assets), or why it cannot be read. */
function unzipProject(bytes: Uint8Array, name: string): Record<string, Uint8Array> | string {
  let total = 0;
  const wanted = (f: UnzipFileInfo): boolean => {
    if (f.name !== PROJECT_SCENE_ENTRY && !(f.name.startsWith(PROJECT_ASSETS_FOLDER) && !f.name.endsWith('/'))) return false;
    total += f.originalSize;
    return total <= MAX_PROJECT_BYTES;
  };
  try {
    const entries = unzipSync(bytes, { filter: wanted });
    if (total > MAX_PROJECT_BYTES) return `"${name}" holds more than ${MAX_PROJECT_BYTES} bytes`;
    return entries;
  } catch (e) {
    return `"${name}" is not a readable zip file: ${e instanceof Error ? e.message : String(e)}`;
  }
}

/** Opens a project file's bytes; `name` is the file's name, for messages and the store. */
export function openProject(bytes: Uint8Array, validation: SceneValidationOptions, name = 'project.zip'): ProjectOpenResult {
  const entries = unzipProject(bytes, name);
  if (typeof entries === 'string') return refuse(entries);
  const sceneBytes = entries[PROJECT_SCENE_ENTRY];
  if (sceneBytes === undefined) return refuse(`"${name}" has no ${PROJECT_SCENE_ENTRY}`);
  const assets = new Map<string, Uint8Array>();
  for (const entry of Object.keys(entries).sort()) {
    if (entry === PROJECT_SCENE_ENTRY) continue;
    const asset = entry.slice(PROJECT_ASSETS_FOLDER.length);
    if (!isAssetName(asset)) return refuse(`"${name}" has an asset with an unsafe name: "${asset}"`, ['assets', asset]);
    assets.set(asset, entries[entry]);
  }
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(sceneBytes);
  } catch {
    return { ok: false, diagnostics: [diagnostic('editor/not-json', [], `${PROJECT_SCENE_ENTRY} in "${name}" is not UTF-8 text`)] };
  }
  const opened = openText(text, `${name}/${PROJECT_SCENE_ENTRY}`, validation);
  if (!opened.ok) return opened;
  return {
    ok: true, doc: opened.doc, name, assets, diagnostics: opened.diagnostics,
    ...(opened.migratedFrom !== undefined ? { migratedFrom: opened.migratedFrom } : {}),
  };
}
