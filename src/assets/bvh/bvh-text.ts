/**
 * Small text helpers for the BVH reader: strict number parsing and line tokenizing.
 * Import-time code: allocates.
 */

// A decimal number as BVH writers print it: sign, digits, optional fraction, optional
// exponent. Rejects what `Number()` would also accept (hex, "Infinity", "") and NaN spellings.
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/** The finite number `token` spells, or null when it is not a plain decimal number. */
export function parseStrictNumber(token: string): number | null {
  if (!NUMBER.test(token)) return null;
  const v = Number(token);
  return Number.isFinite(v) ? v : null;
}

/** Splits text into lines (LF, CRLF or CR). */
export function splitLines(text: string): string[] {
  return text.split(/\r\n|\r|\n/);
}

/** The whitespace-separated tokens of one line, with braces always standing alone. */
export function tokenizeLine(line: string): string[] {
  const spaced = line.indexOf('{') >= 0 || line.indexOf('}') >= 0 ? line.replace(/[{}]/g, ' $& ') : line;
  const trimmed = spaced.trim();
  return trimmed.length === 0 ? [] : trimmed.split(/\s+/);
}

/**
 * The UTF-8 size of `text` in bytes, counted only as far as needed to know whether it
 * exceeds `cap` (a string is at least as many bytes as it has UTF-16 units).
 */
export function utf8SizeOver(text: string, cap: number): boolean {
  if (text.length > cap) return true;
  if (text.length * 3 <= cap) return false;
  let bytes = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c < 0xdc00) { bytes += 4; i++; } // a surrogate pair
    else bytes += 3;
    if (bytes > cap) return true;
  }
  return false;
}
