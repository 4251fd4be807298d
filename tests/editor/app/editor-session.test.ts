/**
 * One open editor without the page: a file that is not a scene opens nothing and says why;
 * a project saved by the top bar opens back with its assets; the share link carries the
 * document; an edit re-simulates the running scene; unsaved edits are offered again by the
 * next session on the same IndexedDB, and a discarded offer is not made again.
 */
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { decodeSceneLink } from '../../../src/runtime/links/index.ts';
import type { SceneDocument, StandardEnv } from '../../../src/runtime/scene/index.ts';
import { createEditorSession, shareBase, type EditorSession } from '../../../src/editor/app/editor-session.ts';
import { manualFrames, PAGE_URL, publicFetch, quietConversation, standardEnv } from './fixtures.ts';

let env: StandardEnv;
let doc: SceneDocument;
beforeAll(async () => {
  env = await standardEnv();
  doc = quietConversation(env);
});

const open: EditorSession[] = [];
afterEach(() => { for (const s of open.splice(0)) s.dispose(); });

interface Saved { data: string | Uint8Array; name: string; mime: string }
function session(db: IDBFactory = new IDBFactory(), saved: Saved[] = [], copied: string[] = []): EditorSession {
  const s = createEditorSession({
    env, doc, name: 'talk.json', pageUrl: `${PAGE_URL}?test#scene=1.abc`, db, frames: manualFrames(),
    io: { fetch: publicFetch, ask: async () => false },
    saveFile: (data, name, mime) => saved.push({ data, name, mime }),
    copyText: (t) => copied.push(t),
  });
  open.push(s);
  return s;
}
const moveAnn = (s: EditorSession, x: number): void =>
  s.apply({ label: 'Move ann', changes: [{ op: 'set', path: ['characters', 0, 'position'], value: [x, 0, -1] }] });
const until = async (check: () => boolean): Promise<void> => {
  for (let i = 0; i < 200 && !check(); i++) await new Promise((r) => setTimeout(r, 5));
  expect(check()).toBe(true);
};

describe('editor session', () => {
  it('opens nothing from a file that is not a scene, keeps the document and says why', async () => {
    const s = session();
    const before = s.store.getState().doc;
    expect(await s.openFileBytes(new TextEncoder().encode('{"kind":"posegraph"}'), 'graph.json')).toBe(false);
    expect(await s.openFileBytes(new Uint8Array([1, 2, 3]), 'x.bin')).toBe(false);
    expect(s.store.getState().doc).toBe(before);
    const notices = s.notices.getState().notices;
    expect(notices.map((n) => [n.tone, n.title])).toEqual([
      ['error', '"x.bin" opened nothing; the current scene is kept'], ['error', '"graph.json" opened nothing; the current scene is kept'],
    ]);
    expect(notices[1].diagnostics.map((d) => [d.code, d.path])).toEqual([['editor/not-a-scene', ['kind']]]);
  });

  it('saves a project that opens back with its assets, and downloads JSON that is marked saved', async () => {
    const saved: Saved[] = [];
    const s = session(undefined, saved);
    s.assets.set('level.obj', new Uint8Array([7, 8]));
    moveAnn(s, 2);
    s.saveProjectFile();
    expect(saved[0]).toMatchObject({ name: 'talk.zip', mime: 'application/zip' });
    expect(s.store.getState().dirty).toBe(false);
    const other = session();
    expect(await other.openFileBytes(saved[0].data as Uint8Array, 'talk.zip')).toBe(true);
    expect(other.store.getState().doc.characters[0].position).toEqual([2, 0, -1]);
    expect([...other.assets.keys()]).toEqual(['level.obj']);
    moveAnn(s, 3);
    s.downloadJson();
    expect(saved[1]).toMatchObject({ name: 'talk.json', mime: 'application/json' });
    expect(JSON.parse(saved[1].data as string).characters[0].position).toEqual([3, 0, -1]);
    expect(s.store.getState().dirty).toBe(false);
  });

  it('shares a link to the page (no query, no old hash) that carries the document, and copies it', () => {
    const copied: string[] = [];
    const s = session(undefined, [], copied);
    moveAnn(s, -2);
    const r = s.shareLink();
    if (r.kind !== 'link') throw new Error('expected a link');
    expect(r.url.startsWith(`${shareBase(PAGE_URL)}#scene=1.`)).toBe(true);
    expect(copied).toEqual([r.url]);
    const back = decodeSceneLink(r.url.slice(r.url.indexOf('#')));
    expect(back.ok && (back.value as SceneDocument).characters[0].position).toEqual([-2, 0, -1]);
    expect(s.share.getState().result).toBe(r);
  });

  it('re-simulates the running scene on an edit, keeping the frame', () => {
    const s = session();
    s.runner.step(45);
    moveAnn(s, 1);
    const r = s.runner.state.getState();
    expect([r.builds, r.frame]).toEqual([2, 45]);
    expect(r.sim?.world.character('ann')?.root.position[0]).not.toBe(-3);
  });

  it('offers the unsaved edits of the previous session, and a discarded offer is not made again', async () => {
    const db = new IDBFactory();
    const first = session(db);
    moveAnn(first, 1.5);
    await first.autosave.flush();
    first.dispose();

    const second = session(db);
    await until(() => second.recovery.getState().offer !== null);
    expect(second.recovery.getState().offer?.label).toBe('Move ann');
    second.recover();
    expect(second.store.getState().doc.characters[0].position).toEqual([1.5, 0, -1]);
    expect(second.store.getState().dirty).toBe(true);
    second.discardRecovery();
    await second.autosave.flush();
    second.dispose();

    const third = session(db);
    await until(() => third.recovery.getState().offer !== null);
    third.discardRecovery();
    await third.autosave.flush();
    third.dispose();
    const fourth = session(db);
    await fourth.autosave.recover();
    expect(fourth.recovery.getState().offer).toBeNull();
  });

  it('says that importing models is not built yet', () => {
    const s = session();
    s.onImportAsset({ name: 'robot.glb' });
    expect(s.notices.getState().notices[0].title).toContain('import not built yet');
  });
});
