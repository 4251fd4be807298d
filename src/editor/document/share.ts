/**
 * The share button: a `#scene=` link (src/runtime/links) when it is at most
 * MAX_SHARE_LINK_BYTES long, otherwise a file (`editor/link-too-long`, a note: the UI offers
 * a download instead). A scene that names local-only assets still gets its link, with an
 * `editor/local-assets` warning that names them: the link cannot carry them (a project file
 * can), and the other side finds the same `asset:` names with localAssetRefs.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { sceneLinkUrl } from '../../runtime/links/index.ts';
import { localAssetRefs } from './local-assets.ts';
import { stableStringify } from './serialize.ts';

/** The longest link the share button copies, in bytes (8 KiB). */
export const MAX_SHARE_LINK_BYTES = 8 * 1024;

/** What sharing gives. `diagnostics` holds the local-assets warning, when there is one. */
export type ShareResult =
  | { readonly kind: 'link'; readonly url: string; readonly bytes: number; readonly diagnostics: readonly Diagnostic[] }
  | { readonly kind: 'file'; readonly reason: Diagnostic; readonly diagnostics: readonly Diagnostic[] };

/** The `editor/local-assets` warning for a document, if it names local-only assets. */
export function localAssetsWarning(doc: unknown): Diagnostic | undefined {
  const refs = localAssetRefs(doc);
  if (refs.length === 0) return undefined;
  const names = [...new Set(refs.map((r) => r.name))];
  return diagnostic('editor/local-assets', refs[0].path,
    `The scene uses ${names.length === 1 ? 'a file' : `${names.length} files`} that exist only on this machine (${names.join(', ')}); save a project file to take ${names.length === 1 ? 'it' : 'them'} along.`);
}

/**
 * Makes the share link of a document against the page URL `baseUrl` (its hash is replaced),
 * or says to offer a file. `maxLinkBytes` defaults to MAX_SHARE_LINK_BYTES.
 */
export function shareScene(doc: unknown, baseUrl: string, options: { readonly maxLinkBytes?: number } = {}): ShareResult {
  const max = options.maxLinkBytes ?? MAX_SHARE_LINK_BYTES;
  const warning = localAssetsWarning(doc);
  const diagnostics = warning !== undefined ? [warning] : [];
  let url: string;
  try {
    url = sceneLinkUrl(baseUrl, stableStringify(doc, 0));
  } catch (e) {
    // sceneLinkUrl refuses scenes over the link format's own cap
    if (!(e instanceof RangeError)) throw e;
    return { kind: 'file', reason: diagnostic('editor/link-too-long', [], `The scene is too large for any link (${e.message}); download it as a file.`), diagnostics };
  }
  const bytes = new TextEncoder().encode(url).length;
  if (bytes > max) {
    return { kind: 'file', reason: diagnostic('editor/link-too-long', [], `The link would be ${bytes} bytes, more than ${max}; download the scene as a file instead.`), diagnostics };
  }
  return { kind: 'link', url, bytes, diagnostics };
}
