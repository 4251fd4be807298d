/**
 * The scene file's text, made to diff well: every object's keys in one fixed order (`kind`,
 * `schemaVersion` and `id` first, the rest sorted by code unit), so the same document always
 * gives the same bytes however it was edited; 2-space indent and a newline at the end.
 * Nothing is dropped: what the document holds is what the file holds.
 */

/** Keys written first, in this order, wherever they occur. */
const LEADING_KEYS: readonly string[] = ['kind', 'schemaVersion', 'id'];

function compareKeys(a: string, b: string): number {
  const ra = LEADING_KEYS.indexOf(a), rb = LEADING_KEYS.indexOf(b);
  if (ra !== rb) return (ra < 0 ? LEADING_KEYS.length : ra) - (rb < 0 ? LEADING_KEYS.length : rb);
  return a < b ? -1 : a > b ? 1 : 0;
}

/** JSON.stringify replacer that rebuilds plain objects with their keys in order. */
function orderKeys(_key: string, value: unknown): unknown {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return value;
  const keys = Object.keys(value).sort(compareKeys);
  // defineProperty keeps a "__proto__" key as data; integer-like keys still come first
  // (JSON.stringify enumerates them in ascending order), which is as stable
  const out: Record<string, unknown> = {};
  for (const k of keys) Object.defineProperty(out, k, { value: (value as Record<string, unknown>)[k], enumerable: true, writable: true, configurable: true });
  return out;
}

/** JSON text with stable key order; `indent` spaces per level (0: one line). */
export function stableStringify(value: unknown, indent = 2): string {
  return JSON.stringify(value, orderKeys, indent === 0 ? undefined : indent);
}

/** The scene file text: stable key order, 2-space indent, newline at the end. */
export function serializeScene(doc: unknown): string {
  return `${stableStringify(doc, 2)}\n`;
}
