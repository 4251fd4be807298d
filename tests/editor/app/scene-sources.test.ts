/**
 * Where the first document comes from: the plaza without a link, a `#scene=` link, a
 * `?scene=` URL; a broken link, a missing file and declined remote assets open a new scene
 * instead and say why; local-only assets are not asked about.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { encodeSceneLink } from '../../../src/runtime/links/index.ts';
import type { StandardEnv } from '../../../src/runtime/scene/index.ts';
import { fetchedAssetUrls, loadInitialScene, nameFromUrl } from '../../../src/editor/app/scene-sources.ts';
import { exampleText, PAGE_URL, publicFetch, standardEnv } from './fixtures.ts';

let env: StandardEnv;
beforeAll(async () => { env = await standardEnv(); });

const never = async (): Promise<boolean> => { throw new Error('asked'); };
const io = (ask: (origins: string[]) => Promise<boolean> = never) => ({ fetch: publicFetch, ask });

describe('initial scene', () => {
  it('opens the plaza without a link', async () => {
    const r = await loadInitialScene(PAGE_URL, env.validation, io());
    expect([r.source, r.name, r.doc.title, r.refused]).toEqual(['default', 'plaza.json', 'Plaza', []]);
  });

  it('opens the scene a share link carries, and a ?scene= URL', async () => {
    const link = await loadInitialScene(`${PAGE_URL}#${encodeSceneLink(exampleText('conversation'))}`, env.validation, io());
    expect([link.source, link.doc.title]).toEqual(['link', 'Conversation (Figure 7)']);
    const url = await loadInitialScene(`${PAGE_URL}?scene=assets/scenes/theatre.json`, env.validation, io());
    expect([url.source, url.name, url.doc.title]).toEqual(['url', 'theatre.json', 'Theatre']);
  });

  it('opens a new scene instead of a broken link, a missing file or a scene with errors, and keeps why', async () => {
    const broken = await loadInitialScene(`${PAGE_URL}#scene=1.@@@`, env.validation, io());
    expect([broken.source, broken.doc.title, broken.refused.map((d) => d.code)]).toEqual(['new', 'Untitled scene', ['link/encoding']]);
    const missing = await loadInitialScene(`${PAGE_URL}?scene=assets/scenes/nothing.json`, env.validation, io());
    expect(missing.refused.map((d) => d.code)).toEqual(['link/fetch']);
    const doc = JSON.parse(exampleText('conversation')) as { characters: Record<string, unknown>[] };
    doc.characters[0].colour = 'red';
    const invalid = await loadInitialScene(`${PAGE_URL}#${encodeSceneLink(JSON.stringify(doc))}`, env.validation, io());
    expect(invalid.refused.map((d) => [d.code, d.path])).toEqual([['scene/unknown-field', ['characters', 0, 'colour']]]);
  });

  it('asks before remote assets, and a no opens nothing', async () => {
    const doc = JSON.parse(exampleText('conversation')) as { environment: Record<string, unknown> };
    doc.environment.meshes = [{ src: 'https://assets.example.org/level.obj' }];
    const href = `${PAGE_URL}#${encodeSceneLink(JSON.stringify(doc))}`;
    const asked: string[][] = [];
    const declined = await loadInitialScene(href, env.validation, io(async (o) => { asked.push(o); return false; }));
    expect(asked).toEqual([['https://assets.example.org']]);
    expect(declined.refused.map((d) => d.code)).toEqual(['link/remote-declined']);
    const agreed = await loadInitialScene(href, env.validation, io(async () => true));
    expect(agreed.source).toBe('link');
  });

  it('does not count local-only assets as URLs to fetch', () => {
    expect(fetchedAssetUrls({ environment: { meshes: [{ src: 'asset:level.obj' }, { src: 'https://x.org/a.obj' }, { obj: 'v 0 0 0' }] } })).toEqual(['https://x.org/a.obj']);
    expect(nameFromUrl('http://editor.test/assets/scenes/plaza.json')).toBe('plaza.json');
  });
});
