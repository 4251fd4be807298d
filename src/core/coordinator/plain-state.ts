/**
 * Copying plain-data state in place: numbers, strings, booleans, null, typed arrays, arrays
 * and plain objects. Restoring a snapshot writes into the live state object, so the
 * choreographer that holds it needs no restore method of its own.
 */

/** Writes `source` into `target` in place (typed arrays with set, objects key by key). */
export function copyPlainState(target: object, source: unknown): void {
  if (source === null || typeof source !== 'object') throw new Error('[coordinator] a state snapshot must be an object');
  const t = target as Record<string, unknown>;
  const s = source as Record<string, unknown>;
  for (const key of Object.keys(s)) {
    const sv = s[key];
    const tv = t[key];
    if (ArrayBuffer.isView(tv) && ArrayBuffer.isView(sv) && !(tv instanceof DataView)) {
      (tv as unknown as { set(a: ArrayLike<number>): void }).set(sv as unknown as ArrayLike<number>);
    } else if (Array.isArray(sv)) {
      t[key] = structuredClone(sv);
    } else if (sv !== null && typeof sv === 'object' && tv !== null && typeof tv === 'object') {
      copyPlainState(tv, sv);
    } else {
      t[key] = structuredClone(sv);
    }
  }
}
