/** Share links: round trips, a known vector, every refusal code, and the size limit. */
import { deflateSync, inflateSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { encodeBase64Url } from '../../../src/runtime/links/base64url.ts';
import {
  LINK_FORMAT_VERSION, MAX_SCENE_BYTES, decodeSceneLink, encodeSceneLink, sceneLinkUrl,
} from '../../../src/runtime/links/share-link.ts';
import type { LinkResult } from '../../../src/runtime/links/link-result.ts';

/** The one diagnostic code of a refused result (fails the test on success). */
function codeOf(result: LinkResult): string[] {
  expect(result.ok).toBe(false);
  return result.ok ? [] : result.diagnostics.map((d) => d.code);
}

/** A hand-made link: raw deflate of the bytes, base64url by Node's encoder (the reference). */
function handMade(bytes: Uint8Array, version = '1'): string {
  return `scene=${version}.${Buffer.from(deflateSync(bytes)).toString('base64url')}`;
}

function variedJson(targetBytes: number): string {
  const items: unknown[] = [];
  let s = 42;
  let size = 0;
  for (let i = 0; size < targetBytes; i++) {
    s = (s * 1103515245 + 12345) >>> 0;
    const item = { id: `c${i}`, x: (s % 10007) / 7, tags: [s % 13, 'π', s.toString(36)], ok: (s & 1) === 1 };
    items.push(item);
    size += JSON.stringify(item).length + 1;
  }
  return JSON.stringify({ kind: 'scene', schemaVersion: 1, items });
}

describe('share links', () => {
  it('round-trips small, 1 MB varied and unicode JSON with only base64url characters', () => {
    const texts = [
      '{"a":1}', '[]', 'null', '"x"',
      JSON.stringify({ name: 'Zoë 日本語 🙂👩‍👩‍👧 \u0000 \u2028', nested: { list: [1, 2.5, -3e-9, true, null] } }),
      variedJson(1 << 20),
    ];
    expect(texts[5].length).toBeGreaterThan(1 << 20);
    for (const text of texts) {
      const link = encodeSceneLink(text);
      expect(link).toMatch(/^scene=1\.[A-Za-z0-9_-]*$/);
      const result = decodeSceneLink(`#${link}`);
      expect(result).toEqual({ ok: true, text, value: JSON.parse(text) });
    }
  });

  it('writes raw deflate level 9 of the UTF-8 text (a known vector)', () => {
    const link = encodeSceneLink('{"a":1}');
    expect(LINK_FORMAT_VERSION).toBe(1);
    const data = Buffer.from(link.slice('scene=1.'.length), 'base64url');
    expect(new TextDecoder().decode(inflateSync(data))).toBe('{"a":1}');
    expect(link).toBe(`scene=1.${Buffer.from(deflateSync(new TextEncoder().encode('{"a":1}'), { level: 9 })).toString('base64url')}`);
    expect(decodeSceneLink(link)).toEqual({ ok: true, text: '{"a":1}', value: { a: 1 } });
  });

  it('decodes a hand-made link, also among other hash parameters', () => {
    const text = '{"kind":"scene","characters":[{"id":"ada","pos":[1,0,2]}]}';
    const link = handMade(new TextEncoder().encode(text));
    expect(decodeSceneLink(link)).toMatchObject({ ok: true, text });
    expect(decodeSceneLink(`#view=top&${link}&debug`)).toMatchObject({ ok: true, text });
  });

  it('builds a share URL, replacing any hash on the base', () => {
    const url = sceneLinkUrl('https://example.org/app/?x=1#old=2', '{"a":1}');
    expect(url).toBe(`https://example.org/app/?x=1#${encodeSceneLink('{"a":1}')}`);
    expect(decodeSceneLink(new URL(url).hash)).toMatchObject({ ok: true, value: { a: 1 } });
  });

  it('refuses format errors with link/format, naming the versions', () => {
    expect(codeOf(decodeSceneLink('#view=top'))).toEqual(['link/format']);
    expect(codeOf(decodeSceneLink(''))).toEqual(['link/format']);
    expect(codeOf(decodeSceneLink('scene=eJyrVg'))).toEqual(['link/format']);
    const future = decodeSceneLink(handMade(new TextEncoder().encode('{}'), '2'));
    expect(codeOf(future)).toEqual(['link/format']);
    if (!future.ok) expect(future.diagnostics[0].message).toMatch(/version 2.*version 1/);
  });

  it('refuses bad base64url with link/encoding', () => {
    const good = encodeSceneLink('{"a":1}');
    expect(codeOf(decodeSceneLink(`${good}=`))).toEqual(['link/encoding']);
    expect(codeOf(decodeSceneLink('scene=1.ab+/'))).toEqual(['link/encoding']);
    expect(codeOf(decodeSceneLink('scene=1.abc!'))).toEqual(['link/encoding']);
    expect(codeOf(decodeSceneLink('scene=1.abcde'))).toEqual(['link/encoding']);
  });

  it('refuses corrupt or truncated data with link/inflate', () => {
    const bytes = deflateSync(new TextEncoder().encode(variedJson(4000)));
    expect(codeOf(decodeSceneLink(`scene=1.${encodeBase64Url(bytes.subarray(0, bytes.length - 20))}`))).toEqual(['link/inflate']);
    expect(codeOf(decodeSceneLink(`scene=1.${encodeBase64Url(new Uint8Array([0xff, 0xfe, 0xfd]))}`))).toEqual(['link/inflate']);
    expect(codeOf(decodeSceneLink('scene=1.'))).toEqual(['link/inflate']);
  });

  it('refuses text that is not JSON or not UTF-8 with link/json', () => {
    expect(codeOf(decodeSceneLink(handMade(new TextEncoder().encode('{"a":')))))
      .toEqual(['link/json']);
    expect(codeOf(decodeSceneLink(handMade(new TextEncoder().encode('alert(1)'))))).toEqual(['link/json']);
    expect(codeOf(decodeSceneLink(handMade(new Uint8Array([0x22, 0xc3, 0x28, 0x22]))))).toEqual(['link/json']);
  });

  it('takes a scene of exactly MAX_SCENE_BYTES and refuses one byte more', () => {
    const exact = `"${'a'.repeat(MAX_SCENE_BYTES - 2)}"`;
    expect(decodeSceneLink(encodeSceneLink(exact))).toMatchObject({ ok: true, text: exact });
    const over = `"${'a'.repeat(MAX_SCENE_BYTES - 1)}"`;
    expect(() => encodeSceneLink(over)).toThrow(RangeError);
    expect(() => encodeSceneLink(`"${'é'.repeat(MAX_SCENE_BYTES / 2)}"`)).toThrow(RangeError);
    expect(codeOf(decodeSceneLink(handMade(new TextEncoder().encode(over))))).toEqual(['link/too-large']);
  });

  it('refuses over-long link data with link/too-large before decoding it', () => {
    expect(codeOf(decodeSceneLink(`scene=1.${'A'.repeat(8 << 20)}`))).toEqual(['link/too-large']);
  });
});
