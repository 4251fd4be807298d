/** Scene sources, fetching a scene URL with a fake fetch, and asking about remote assets. */
import { describe, expect, it } from 'vitest';
import { confirmRemoteAssets, fetchSceneText, sceneSourceFromLocation } from '../../../src/runtime/links/scene-url.ts';
import { encodeSceneLink } from '../../../src/runtime/links/share-link.ts';
import type { LinkResult } from '../../../src/runtime/links/link-result.ts';

type FetchFn = (input: string, init?: RequestInit) => Promise<Response>;

/** A fake fetch that records its calls and answers with `answer`. */
function fakeFetch(answer: FetchFn): { fetch: typeof fetch; calls: string[] } {
  const calls: string[] = [];
  const fn: FetchFn = (input, init) => { calls.push(input); return answer(input, init); };
  return { fetch: fn as unknown as typeof fetch, calls };
}

/** A body stream of `chunks` chunks of `size` bytes (endless when chunks is Infinity). */
function chunkStream(chunks: number, size: number, fill = 0x20) {
  const state = { pulls: 0, cancelled: false };
  const stream = new ReadableStream<Uint8Array>({
    pull(controller) {
      if (state.pulls >= chunks) { controller.close(); return; }
      state.pulls++;
      controller.enqueue(new Uint8Array(size).fill(fill));
    },
    cancel() { state.cancelled = true; },
  }, { highWaterMark: 0 });
  return { stream, state };
}

function codeOf(result: LinkResult): string[] {
  expect(result.ok).toBe(false);
  return result.ok ? [] : result.diagnostics.map((d) => d.code);
}

describe('sceneSourceFromLocation', () => {
  it('prefers a #scene= hash, then ?scene=<url> resolved against the page, else none', () => {
    const hash = `#${encodeSceneLink('{}')}`;
    expect(sceneSourceFromLocation(`https://a.org/app/?scene=x.json${hash}`)).toEqual({ kind: 'hash', hash });
    expect(sceneSourceFromLocation(`https://a.org/app/#v=1&${hash.slice(1)}`)).toEqual({ kind: 'hash', hash: `#v=1&${hash.slice(1)}` });
    expect(sceneSourceFromLocation('https://a.org/app/index.html?scene=scenes/one.json'))
      .toEqual({ kind: 'url', url: 'https://a.org/app/scenes/one.json' });
    expect(sceneSourceFromLocation('https://a.org/app/?scene=https%3A%2F%2Fb.org%2Fs.json%3Fv%3D2#view=top'))
      .toEqual({ kind: 'url', url: 'https://b.org/s.json?v=2' });
    expect(sceneSourceFromLocation('https://a.org/app/?scene=javascript%3Aalert(1)'))
      .toEqual({ kind: 'url', url: 'javascript:alert(1)' });
    expect(sceneSourceFromLocation('https://a.org/app/#view=top')).toEqual({ kind: 'none' });
    expect(sceneSourceFromLocation('https://a.org/app/?scene=')).toEqual({ kind: 'none' });
    expect(sceneSourceFromLocation('not a url')).toEqual({ kind: 'none' });
  });
});

describe('fetchSceneText', () => {
  it('fetches and parses a scene', async () => {
    const { fetch, calls } = fakeFetch(async () => new Response(chunkStream(1, 0).stream.pipeThrough(new TransformStream({
      transform(_c, ctl) { ctl.enqueue(new TextEncoder().encode('{"kind":')); ctl.enqueue(new TextEncoder().encode('"scene"}')); },
    }))));
    const result = await fetchSceneText('https://b.org/s.json', { fetch });
    expect(result).toEqual({ ok: true, text: '{"kind":"scene"}', value: { kind: 'scene' } });
    expect(calls).toEqual(['https://b.org/s.json']);
  });

  it('reports a 404 and a network error as link/fetch with the status', async () => {
    const notFound = fakeFetch(async () => new Response('missing', { status: 404 }));
    const result = await fetchSceneText('https://b.org/s.json', { fetch: notFound.fetch });
    expect(codeOf(result)).toEqual(['link/fetch']);
    if (!result.ok) expect(result.diagnostics[0].message).toContain('404');
    const offline = fakeFetch(async () => { throw new TypeError('Failed to fetch'); });
    expect(codeOf(await fetchSceneText('https://b.org/s.json', { fetch: offline.fetch }))).toEqual(['link/fetch']);
  });

  it('stops reading an endless body past maxBytes, cancelling the stream', async () => {
    const { stream, state } = chunkStream(Infinity, 1000);
    const { fetch } = fakeFetch(async () => new Response(stream));
    const result = await fetchSceneText('http://b.org/s.json', { fetch, maxBytes: 10_000 });
    expect(codeOf(result)).toEqual(['link/too-large']);
    expect(state.cancelled).toBe(true);
    expect(state.pulls).toBeLessThanOrEqual(12);
  });

  it('accepts a body of exactly maxBytes', async () => {
    const { stream } = chunkStream(10, 1000);
    const { fetch } = fakeFetch(async () => new Response(stream));
    const result = await fetchSceneText('http://b.org/s.json', { fetch, maxBytes: 10_000 });
    expect(codeOf(result)).toEqual(['link/json']);
    const ok = fakeFetch(async () => new Response(`"${'a'.repeat(9998)}"`));
    expect((await fetchSceneText('http://b.org/s.json', { fetch: ok.fetch, maxBytes: 10_000 })).ok).toBe(true);
  });

  it('refuses a declared Content-Length over the limit before reading', async () => {
    const { stream, state } = chunkStream(Infinity, 1000);
    const { fetch } = fakeFetch(async () => new Response(stream, { headers: { 'content-length': '999999' } }));
    expect(codeOf(await fetchSceneText('https://b.org/s.json', { fetch, maxBytes: 10_000 }))).toEqual(['link/too-large']);
    expect(state.cancelled).toBe(true);
  });

  it('refuses non-http(s) schemes with link/url and never fetches them', async () => {
    const { fetch, calls } = fakeFetch(async () => new Response('{}'));
    for (const url of ['javascript:alert(1)', 'data:application/json,{}', 'file:///etc/passwd', 'ftp://b.org/s.json', 'scenes/s.json']) {
      expect(codeOf(await fetchSceneText(url, { fetch }))).toEqual(['link/url']);
    }
    expect(calls).toEqual([]);
  });

  it('reports a body that is not JSON as link/json', async () => {
    const { fetch } = fakeFetch(async () => new Response('<html>'));
    expect(codeOf(await fetchSceneText('https://b.org/s.json', { fetch }))).toEqual(['link/json']);
  });
});

describe('confirmRemoteAssets', () => {
  const base = 'https://a.org/app/scene.json';
  function asker(answer: boolean) {
    const asked: string[][] = [];
    return { asked, ask: async (origins: string[]) => { asked.push(origins); return answer; } };
  }

  it('allows same-origin and relative assets without asking', async () => {
    const { asked, ask } = asker(false);
    const result = await confirmRemoteAssets(['clips/walk.glb', '/assets/x.fbx', 'https://a.org/y.glb'], base, ask);
    expect(result).toEqual({ allowed: true, remote: [], diagnostics: [] });
    expect(asked).toEqual([]);
  });

  it('asks once with the distinct origins sorted', async () => {
    const { asked, ask } = asker(true);
    const urls = ['https://z.org/1.glb', 'x.glb', 'https://b.org/2.glb', 'https://z.org/3.glb', 'http://a.org/4.glb'];
    const result = await confirmRemoteAssets(urls, base, ask);
    expect(asked).toEqual([['http://a.org', 'https://b.org', 'https://z.org']]);
    expect(result).toEqual({ allowed: true, remote: ['https://z.org/1.glb', 'https://b.org/2.glb', 'https://z.org/3.glb', 'http://a.org/4.glb'], diagnostics: [] });
  });

  it('reports a decline with link/remote-declined naming the count', async () => {
    const { ask } = asker(false);
    const result = await confirmRemoteAssets(['https://b.org/1.glb', 'https://b.org/2.glb'], base, ask);
    expect(result.allowed).toBe(false);
    expect(result.diagnostics.map((d) => [d.code, d.severity])).toEqual([['link/remote-declined', 'warning']]);
    expect(result.diagnostics[0].message).toContain('2 remote assets');
  });

  it('refuses javascript:, file: and data: URLs with link/url without asking', async () => {
    const { asked, ask } = asker(true);
    const result = await confirmRemoteAssets(['ok.glb', 'javascript:alert(1)', 'file:///x.glb', 'data:,x', 'https://b.org/1.glb'], base, ask);
    expect(result.allowed).toBe(false);
    expect(result.diagnostics.map((d) => [d.code, d.path])).toEqual([
      ['link/url', ['assets', 1]], ['link/url', ['assets', 2]], ['link/url', ['assets', 3]],
    ]);
    expect(asked).toEqual([]);
  });
});
