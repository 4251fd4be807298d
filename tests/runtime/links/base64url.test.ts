/** Unpadded base64url: agrees with Node's encoder (the reference) and refuses bad text. */
import { describe, expect, it } from 'vitest';
import { decodeBase64Url, encodeBase64Url } from '../../../src/runtime/links/base64url.ts';

function bytesOf(length: number, seed: number): Uint8Array {
  const out = new Uint8Array(length);
  let s = seed;
  for (let i = 0; i < length; i++) { s = (s * 1103515245 + 12345) >>> 0; out[i] = s >>> 24; }
  return out;
}

describe('base64url', () => {
  it('matches the RFC 4648 test vectors without padding', () => {
    const vectors: [string, string][] = [['', ''], ['f', 'Zg'], ['fo', 'Zm8'], ['foo', 'Zm9v'], ['foob', 'Zm9vYg'], ['fooba', 'Zm9vYmE'], ['foobar', 'Zm9vYmFy']];
    for (const [plain, coded] of vectors) {
      expect(encodeBase64Url(new TextEncoder().encode(plain))).toBe(coded);
      expect(new TextDecoder().decode(decodeBase64Url(coded))).toBe(plain);
    }
  });

  it('uses - and _ and agrees with Node for every length 0..300 and a large array', () => {
    expect(encodeBase64Url(new Uint8Array([0xfb, 0xff, 0xfe]))).toBe('-__-');
    for (let n = 0; n <= 300; n++) {
      const bytes = bytesOf(n, n + 1);
      const text = encodeBase64Url(bytes);
      expect(text).toBe(Buffer.from(bytes).toString('base64url'));
      expect(decodeBase64Url(text)).toEqual(bytes);
    }
    const big = bytesOf(100_003, 7);
    expect(decodeBase64Url(encodeBase64Url(big))).toEqual(big);
  });

  it('refuses padding, foreign characters, a length of 1 mod 4 and non-zero trailing bits', () => {
    expect(decodeBase64Url('Zg==')).toBeUndefined();
    expect(decodeBase64Url('Zm8=')).toBeUndefined();
    expect(decodeBase64Url('Zm9+')).toBeUndefined();
    expect(decodeBase64Url('Zm9/')).toBeUndefined();
    expect(decodeBase64Url('Zm 9')).toBeUndefined();
    expect(decodeBase64Url('Zm9é')).toBeUndefined();
    expect(decodeBase64Url('Zm9vY')).toBeUndefined();
    expect(decodeBase64Url('Zh')).toBeUndefined();
    expect(decodeBase64Url('Zm8')).toEqual(new TextEncoder().encode('fo'));
    expect(decodeBase64Url('Zm9')).toBeUndefined();
    expect(decodeBase64Url('Zm-')).toBeUndefined();
  });
});
