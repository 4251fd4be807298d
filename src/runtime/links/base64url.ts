/**
 * Unpadded base64url (RFC 4648 section 5: `-` and `_`, no `=`) for share links. Written here,
 * without `atob`/`btoa` or Node's Buffer, so it behaves the same in browsers, workers and Node.
 */

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const LOOKUP = new Int16Array(128).fill(-1);
for (let i = 0; i < ALPHABET.length; i++) LOOKUP[ALPHABET.charCodeAt(i)] = i;

/** The length of the unpadded base64url text of `byteLength` bytes. */
export function base64UrlLength(byteLength: number): number {
  return Math.floor(byteLength / 3) * 4 + [0, 2, 3][byteLength % 3];
}

/** Encodes bytes as unpadded base64url text. */
export function encodeBase64Url(bytes: Uint8Array): string {
  const parts: string[] = [];
  let chunk = '';
  const n3 = bytes.length - (bytes.length % 3);
  for (let i = 0; i < n3; i += 3) {
    const n = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    chunk += ALPHABET[(n >> 18) & 63] + ALPHABET[(n >> 12) & 63] + ALPHABET[(n >> 6) & 63] + ALPHABET[n & 63];
    if (chunk.length >= 8192) { parts.push(chunk); chunk = ''; }
  }
  const rest = bytes.length - n3;
  if (rest > 0) {
    const n = (bytes[n3] << 16) | (rest === 2 ? bytes[n3 + 1] << 8 : 0);
    chunk += ALPHABET[(n >> 18) & 63] + ALPHABET[(n >> 12) & 63] + (rest === 2 ? ALPHABET[(n >> 6) & 63] : '');
  }
  parts.push(chunk);
  return parts.join('');
}

/**
 * Decodes unpadded base64url text; returns undefined when it is not: a character outside
 * the alphabet (`=` padding included), a length of 1 mod 4, or non-zero unused trailing bits
 * (so each byte string has exactly one text).
 */
export function decodeBase64Url(text: string): Uint8Array | undefined {
  const rest = text.length % 4;
  if (rest === 1) return undefined;
  const out = new Uint8Array(Math.floor(text.length / 4) * 3 + (rest === 0 ? 0 : rest - 1));
  let o = 0;
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const ch = text.charCodeAt(i);
    const v = ch < 128 ? LOOKUP[ch] : -1;
    if (v < 0) return undefined;
    n = (n << 6) | v;
    if ((i & 3) === 3) {
      out[o++] = (n >> 16) & 255;
      out[o++] = (n >> 8) & 255;
      out[o++] = n & 255;
      n = 0;
    }
  }
  if (rest === 2) {
    if ((n & 15) !== 0) return undefined;
    out[o] = (n >> 4) & 255;
  } else if (rest === 3) {
    if ((n & 3) !== 0) return undefined;
    out[o++] = (n >> 10) & 255;
    out[o] = (n >> 2) & 255;
  }
  return out;
}
