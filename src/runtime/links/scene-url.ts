/**
 * Where the page's scene comes from (`#scene=` link or `?scene=<url>`), fetching a scene URL
 * with a size cap, and asking the user before a scene's assets are fetched from other origins.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { concat } from './inflate-capped.ts';
import { linkFailure, parseSceneBytes, type LinkResult } from './link-result.ts';
import { MAX_SCENE_BYTES, sceneParam } from './share-link.ts';

/** Where a page's scene comes from. */
export type SceneSource = { kind: 'hash'; hash: string } | { kind: 'url'; url: string } | { kind: 'none' };

/** Options of `fetchSceneText`; `maxBytes` defaults to MAX_SCENE_BYTES. */
export interface FetchSceneOptions {
  fetch: typeof fetch;
  maxBytes?: number;
  signal?: AbortSignal;
}

/** The outcome of `confirmRemoteAssets`. */
export interface RemoteAssetsDecision {
  allowed: boolean;
  remote: string[];
  diagnostics: Diagnostic[];
}

/** Whether a parsed URL is http: or https:. */
function isHttp(url: URL): boolean {
  return url.protocol === 'http:' || url.protocol === 'https:';
}

/**
 * The scene source of a page address: a `#scene=` hash wins; else `?scene=<url>`, URL-decoded
 * and resolved against `href`; else none. An unparsable `href` is none.
 */
export function sceneSourceFromLocation(href: string): SceneSource {
  let page: URL;
  try { page = new URL(href); } catch { return { kind: 'none' }; }
  if (sceneParam(page.hash) !== undefined) return { kind: 'hash', hash: page.hash };
  const target = page.searchParams.get('scene');
  if (target === null || target === '') return { kind: 'none' };
  try { return { kind: 'url', url: new URL(target, page).href }; } catch { return { kind: 'url', url: target }; }
}

/**
 * Fetches a scene from an http(s) URL (`link/url` otherwise), reading the body as a stream
 * and cancelling it as soon as it passes `maxBytes` (`link/too-large`). A network error or a
 * non-2xx status is `link/fetch`; a body that is not UTF-8 JSON is `link/json`.
 */
export async function fetchSceneText(url: string, opts: FetchSceneOptions): Promise<LinkResult> {
  const maxBytes = opts.maxBytes ?? MAX_SCENE_BYTES;
  let target: URL;
  try { target = new URL(url); } catch { return linkFailure('link/url', `The scene URL "${url}" is not an absolute URL.`); }
  if (!isHttp(target)) return linkFailure('link/url', `The scene URL has the scheme ${target.protocol}; only http: and https: are fetched.`);
  let response: Response;
  try {
    response = await opts.fetch(target.href, { signal: opts.signal, credentials: 'same-origin' });
  } catch (e) {
    return linkFailure('link/fetch', `The scene URL could not be fetched (network error: ${e instanceof Error ? e.message : String(e)}).`);
  }
  if (!response.ok) {
    await response.body?.cancel().catch(() => undefined);
    return linkFailure('link/fetch', `The scene URL answered HTTP status ${response.status}.`);
  }
  const tooLarge = (): LinkResult => linkFailure('link/too-large', `The scene at the URL is larger than ${maxBytes} bytes.`);
  const declared = Number(response.headers.get('content-length'));
  if (Number.isFinite(declared) && declared > maxBytes) {
    await response.body?.cancel().catch(() => undefined);
    return tooLarge();
  }
  if (response.body === null) return parseSceneBytes(new Uint8Array(0));
  const reader = response.body.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > maxBytes) {
        await reader.cancel().catch(() => undefined);
        return tooLarge();
      }
      chunks.push(value);
    }
  } catch (e) {
    return linkFailure('link/fetch', `The scene download failed (network error: ${e instanceof Error ? e.message : String(e)}).`);
  }
  return parseSceneBytes(concat(chunks, total));
}

/**
 * Resolves a scene's asset URLs against `baseUrl` and asks once, with the distinct origins
 * sorted, before any asset from another origin is fetched. No remote assets: allowed without
 * asking. A URL that is not http(s) or relative (javascript:, file:, data:, ...) is `link/url`
 * and is never allowed, so the whole set is refused without asking. Declined:
 * `link/remote-declined`. Throws when `baseUrl` itself is not an absolute URL.
 */
export async function confirmRemoteAssets(
  urls: readonly string[],
  baseUrl: string,
  ask: (origins: string[]) => Promise<boolean>,
): Promise<RemoteAssetsDecision> {
  let base: URL;
  try { base = new URL(baseUrl); } catch { throw new Error(`[links] base URL "${baseUrl}" is not an absolute URL`); }
  const diagnostics: Diagnostic[] = [];
  const remote: string[] = [];
  const origins = new Set<string>();
  for (let i = 0; i < urls.length; i++) {
    let url: URL | undefined;
    try { url = new URL(urls[i], base); } catch { url = undefined; }
    if (url === undefined || !isHttp(url)) {
      diagnostics.push(diagnostic('link/url', ['assets', i], `The asset URL "${urls[i].slice(0, 80)}" is not an http(s) or relative URL and is not fetched.`));
    } else if (url.origin !== base.origin) {
      remote.push(url.href);
      origins.add(url.origin);
    }
  }
  if (diagnostics.length > 0) return { allowed: false, remote, diagnostics };
  if (remote.length === 0) return { allowed: true, remote, diagnostics };
  if (await ask([...origins].sort())) return { allowed: true, remote, diagnostics };
  diagnostics.push(diagnostic('link/remote-declined', [],
    `The scene's ${remote.length} remote asset${remote.length === 1 ? '' : 's'} from ${origins.size} other origin${origins.size === 1 ? '' : 's'} will not be fetched.`));
  return { allowed: false, remote, diagnostics };
}
