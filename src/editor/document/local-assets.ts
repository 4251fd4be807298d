/**
 * Local-only assets: files imported on this machine (glTF, VRM, BVH kept in IndexedDB) that a
 * scene names with an `asset:<name>` or a `blob:` URL string, anywhere in the document. A
 * share link cannot carry them; a project file can (project-file.ts).
 */
import type { DocPath, PathKey } from './change.ts';

/** One string in the document that names a local-only asset. */
export interface LocalAssetRef {
  /** The string as written: `asset:robot.glb` or `blob:https://...`. */
  readonly url: string;
  /** For `asset:` URLs the asset's name in a project file (`robot.glb`); for `blob:` the URL. */
  readonly name: string;
  /** Where it is in the document. */
  readonly path: DocPath;
}

/** The asset name of an `asset:` URL. */
export const ASSET_URL_PREFIX = 'asset:';

/** Whether a string names a local-only asset. */
export function isLocalAssetUrl(value: string): boolean {
  return (value.startsWith(ASSET_URL_PREFIX) && value.length > ASSET_URL_PREFIX.length) || value.startsWith('blob:');
}

/** Every string value of the document that names a local-only asset, in document order. */
export function localAssetRefs(doc: unknown): LocalAssetRef[] {
  const out: LocalAssetRef[] = [];
  const path: PathKey[] = [];
  const visit = (value: unknown): void => {
    if (typeof value === 'string') {
      if (isLocalAssetUrl(value)) {
        out.push({ url: value, name: value.startsWith(ASSET_URL_PREFIX) ? value.slice(ASSET_URL_PREFIX.length) : value, path: path.slice() });
      }
    } else if (Array.isArray(value)) {
      for (let i = 0; i < value.length; i++) { path.push(i); visit(value[i]); path.pop(); }
    } else if (typeof value === 'object' && value !== null) {
      for (const [k, v] of Object.entries(value)) { path.push(k); visit(v); path.pop(); }
    }
  };
  visit(doc);
  return out;
}

/** The distinct local-only asset names the document uses, in order of first use. */
export function localAssetNames(doc: unknown): string[] {
  return [...new Set(localAssetRefs(doc).map((r) => r.name))];
}
