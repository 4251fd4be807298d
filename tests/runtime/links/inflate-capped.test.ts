/** The capped inflater: exact limits, and a deflate bomb stopped early. */
import { Deflate, deflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { INPUT_SLICE, inflateCapped } from '../../../src/runtime/links/inflate-capped.ts';
import { encodeBase64Url } from '../../../src/runtime/links/base64url.ts';
import { MAX_SCENE_BYTES, decodeSceneLink } from '../../../src/runtime/links/share-link.ts';

/** Raw deflate of `total` zero bytes, built in 1 MiB pushes (never holds the whole input). */
function zeroBomb(total: number): Uint8Array {
  const parts: Uint8Array[] = [];
  const deflater = new Deflate({ level: 9 }, (chunk) => { parts.push(chunk); });
  const block = new Uint8Array(1 << 20);
  for (let done = 0; done < total; done += block.length) deflater.push(block, done + block.length >= total);
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) { out.set(p, o); o += p.length; }
  return out;
}

describe('inflateCapped', () => {
  const text = new TextEncoder().encode('{"scene":"' + 'ab'.repeat(500) + '"}');
  const packed = deflateSync(text, { level: 9 });

  it('accepts a scene of exactly maxBytes and refuses one a byte over it', () => {
    const exact = inflateCapped(packed, text.length);
    expect(exact.ok).toBe(true);
    if (exact.ok) expect(exact.bytes).toEqual(text);
    const over = inflateCapped(packed, text.length - 1);
    expect(over).toMatchObject({ ok: false, reason: 'too-large' });
  });

  it('inflates input longer than one slice (many pushes)', () => {
    const noisy = new Uint8Array(20_000);
    let s = 1;
    for (let i = 0; i < noisy.length; i++) { s = (s * 69069 + 1) >>> 0; noisy[i] = s >>> 24; }
    const packedNoise = deflateSync(noisy);
    expect(packedNoise.length).toBeGreaterThan(INPUT_SLICE * 10);
    const result = inflateCapped(packedNoise, noisy.length);
    expect(result.ok).toBe(true);
    if (result.ok) expect(result.bytes).toEqual(noisy);
  });

  it('reports corrupt and truncated data as inflate', () => {
    expect(inflateCapped(packed.subarray(0, packed.length >> 1), 1 << 20)).toMatchObject({ ok: false, reason: 'inflate' });
    expect(inflateCapped(new Uint8Array([0xff, 0xff, 0xff, 0xff]), 1 << 20)).toMatchObject({ ok: false, reason: 'inflate' });
    expect(inflateCapped(new Uint8Array(0), 1 << 20)).toMatchObject({ ok: false, reason: 'inflate' });
  });

  it('stops a 50 MB bomb of zeros soon after the limit', () => {
    const bomb = zeroBomb(50 << 20);
    expect(bomb.length).toBeLessThan(100_000);
    const result = inflateCapped(bomb, MAX_SCENE_BYTES);
    expect(result).toMatchObject({ ok: false, reason: 'too-large' });
    // One slice of input inflates to at most ~1032 times its size: it stopped within one slice.
    expect(result.produced).toBeGreaterThan(MAX_SCENE_BYTES);
    expect(result.produced).toBeLessThan(MAX_SCENE_BYTES + (1 << 20));
  });

  it('refuses the bomb as a link with link/too-large without a large allocation', () => {
    const link = `scene=1.${encodeBase64Url(zeroBomb(50 << 20))}`;
    const before = process.memoryUsage().arrayBuffers;
    const result = decodeSceneLink(link);
    const growth = process.memoryUsage().arrayBuffers - before;
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.diagnostics.map((d) => d.code)).toEqual(['link/too-large']);
    expect(growth).toBeLessThan(20 << 20);
  });
});
