/**
 * Where the editor's first document comes from, as the scene page does it
 * (src/runtime/embed/scene-page.ts): a `#scene=` share link, a `?scene=<url>` link, or
 * without either the plaza example. A link that is broken, is not a scene, has errors or
 * names remote assets the user declines opens nothing: the editor starts from a new scene and
 * shows the link's diagnostics. Remote assets (other origins) are fetched only after the
 * user's yes; local-only assets (`asset:` names, travelling in project files) are not URLs
 * to ask about.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { confirmRemoteAssets, decodeSceneLink, fetchSceneText, sceneSourceFromLocation } from '../../runtime/links/index.ts';
import type { SceneDocument, SceneValidationOptions } from '../../runtime/scene/index.ts';
import { isLocalAssetUrl, newScene, openText, openValue, type OpenResult } from '../document/index.ts';

/** The scene the editor opens when the page has no link. */
export const DEFAULT_SCENE_URL = 'assets/scenes/plaza.json';

/** What the page needs from outside: fetch, and the consent question. */
export interface SceneSourceIo {
  readonly fetch: typeof fetch;
  /** Asks whether assets from these origins may be fetched. */
  readonly ask: (origins: string[]) => Promise<boolean>;
}

/** The first document and where it came from. */
export interface InitialScene {
  readonly doc: SceneDocument;
  readonly name: string;
  readonly source: 'link' | 'url' | 'default' | 'new';
  /** Why the link opened nothing (empty when it opened). */
  readonly refused: readonly Diagnostic[];
  /** Warnings of the document that opened. */
  readonly warnings: readonly Diagnostic[];
}

/** The asset URLs a scene names that would be fetched (its environment's meshes, local assets left out). */
export function fetchedAssetUrls(doc: unknown): string[] {
  const meshes = (doc as { environment?: { meshes?: { src?: unknown }[] } } | null)?.environment?.meshes;
  if (!Array.isArray(meshes)) return [];
  return meshes.map((m) => m?.src).filter((s): s is string => typeof s === 'string' && !isLocalAssetUrl(s));
}

/** The opened document once the user has agreed to its remote assets, else why not. */
export async function withConsent(opened: OpenResult, baseUrl: string, ask: SceneSourceIo['ask']): Promise<OpenResult> {
  if (!opened.ok) return opened;
  const consent = await confirmRemoteAssets(fetchedAssetUrls(opened.doc), baseUrl, ask);
  return consent.allowed ? opened : { ok: false, diagnostics: consent.diagnostics };
}

/** The file name of a scene URL (its last path segment), for the store's name. */
export function nameFromUrl(url: string): string {
  try {
    const last = new URL(url).pathname.split('/').filter((p) => p !== '').pop();
    return last !== undefined && last !== '' ? decodeURIComponent(last) : 'scene.json';
  } catch {
    return 'scene.json';
  }
}

/** Fetches and opens a scene by URL (the gallery, `?scene=`). */
export async function openSceneUrl(url: string, validation: SceneValidationOptions, io: SceneSourceIo): Promise<OpenResult> {
  const fetched = await fetchSceneText(url, { fetch: io.fetch });
  if (!fetched.ok) return { ok: false, diagnostics: fetched.diagnostics };
  return withConsent(openText(fetched.text, nameFromUrl(url), validation), url, io.ask);
}

/** Opens the scene a `#scene=` hash carries (checked as a file is, remote assets asked about). */
export async function openSceneLink(hash: string, baseUrl: string, validation: SceneValidationOptions, io: SceneSourceIo): Promise<OpenResult> {
  const link = decodeSceneLink(hash);
  if (!link.ok) return { ok: false, diagnostics: link.diagnostics };
  return withConsent(openValue(link.value, 'shared-scene.json', validation), baseUrl, io.ask);
}

const opened = (r: Extract<OpenResult, { ok: true }>, source: InitialScene['source']): InitialScene =>
  ({ doc: r.doc, name: r.name, source, refused: [], warnings: r.diagnostics });
const refusedLink = (diagnostics: readonly Diagnostic[]): InitialScene =>
  ({ doc: newScene(), name: 'untitled.json', source: 'new', refused: diagnostics, warnings: [] });

/** The editor's first document for the page at `href` (see the file comment). */
export async function loadInitialScene(href: string, validation: SceneValidationOptions, io: SceneSourceIo): Promise<InitialScene> {
  const source = sceneSourceFromLocation(href);
  if (source.kind === 'hash') {
    const r = await openSceneLink(source.hash, href, validation, io);
    return r.ok ? opened(r, 'link') : refusedLink(r.diagnostics);
  }
  if (source.kind === 'url') {
    const r = await openSceneUrl(source.url, validation, io);
    return r.ok ? opened(r, 'url') : refusedLink(r.diagnostics);
  }
  const r = await openSceneUrl(new URL(DEFAULT_SCENE_URL, href).href, validation, io);
  return r.ok ? opened(r, 'default') : refusedLink(r.diagnostics);
}
