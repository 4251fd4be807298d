/**
 * Open, new and save: a file that is not JSON, not a scene, or a scene with errors opens
 * nothing and the current document stays; example scenes round-trip through serializeScene
 * (stable key order, 2-space indent, newline at the end, nothing dropped); older versions
 * are migrated; the new-scene template is a valid scene.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createDocumentStore, newScene, openInto, openText, sceneValidator, serializeScene, stableStringify } from '../../../src/editor/document/index.ts';
import { exampleDoc, exampleText, makeValidation } from './fixtures.ts';

const validation = makeValidation();
const codes = (r: { diagnostics: readonly { code: string }[] }) => r.diagnostics.map((d) => d.code);

describe('openText', () => {
  it('refuses text that is not JSON (editor/not-json)', () => {
    const r = openText('{"kind": "adapt-scene",', 'broken.json', validation);
    expect(r.ok).toBe(false);
    expect(codes(r)).toEqual(['editor/not-json']);
    expect(r.diagnostics[0].message).toContain('broken.json');
  });

  it('refuses JSON that is not a scene (editor/not-a-scene)', () => {
    for (const text of ['[1, 2]', '"scene"', 'null', '{"kind": "posegraph", "schemaVersion": 1}', '{"characters": []}']) {
      const r = openText(text, 'other.json', validation);
      expect(r.ok, text).toBe(false);
      expect(codes(r), text).toEqual(['editor/not-a-scene']);
    }
  });

  it('refuses a scene with errors, with their JSON paths', () => {
    const doc = JSON.parse(exampleText('conversation'));
    doc.characters[1].type = 'ghost';
    const r = openText(JSON.stringify(doc), 'bad.json', validation);
    expect(r.ok).toBe(false);
    expect(r.diagnostics.map((d) => [d.code, d.path])).toContainEqual(['scene/unknown-type', ['characters', 1, 'type']]);
  });

  it('opens a scene, with a byte order mark too', () => {
    const r = openText(`\uFEFF${exampleText('theatre')}`, 'theatre.json', validation);
    expect(r.ok && r.doc.title).toBe('Theatre');
    expect(r.ok && r.name).toBe('theatre.json');
  });

  it('migrates a version 1 scene and says so', () => {
    const r = openText(readFileSync('src/runtime/scene/migrations/golden/v1.json', 'utf8'), 'old.json', validation);
    expect(r.ok && r.doc.schemaVersion).toBe(2);
    expect(r.ok && r.migratedFrom).toBe(1);
  });
});

describe('openInto', () => {
  it('keeps the current document when the file does not open', () => {
    const doc = exampleDoc('conversation', validation);
    const store = createDocumentStore({ doc, validate: sceneValidator(validation), name: 'conversation.json' });
    store.getState().apply({ label: 'Seed', changes: [{ op: 'set', path: ['seed'], value: 99 }] });
    const before = store.getState();
    for (const text of ['not json', '{"kind": "other"}', '{"kind": "adapt-scene", "schemaVersion": 2}']) {
      expect(openInto(store, text, 'x.json', validation).ok).toBe(false);
      expect(store.getState()).toBe(before);
    }
  });

  it('replaces the document, clean and with a fresh history, when the file opens', () => {
    const store = createDocumentStore({ doc: newScene(), validate: sceneValidator(validation) });
    store.getState().apply({ label: 'Seed', changes: [{ op: 'set', path: ['seed'], value: 99 }] });
    expect(openInto(store, exampleText('plaza'), 'plaza.json', validation).ok).toBe(true);
    expect(store.getState()).toMatchObject({ name: 'plaza.json', dirty: false });
    expect(store.getState().doc.title).toBe('Plaza');
    expect(store.getState().history.past).toEqual([]);
  });
});

describe('serializeScene', () => {
  it('writes kind, schemaVersion and id first, then sorted keys, 2-space indent, newline at the end', () => {
    const text = serializeScene({ z: 1, id: 'a', kind: 'k', schemaVersion: 2, b: { y: [1, { d: 1, c: 2 }], x: null } });
    expect(text).toBe(`${JSON.stringify({ kind: 'k', schemaVersion: 2, id: 'a', b: { x: null, y: [1, { c: 2, d: 1 }] }, z: 1 }, null, 2)}\n`);
  });

  it('gives the same text however the keys were ordered', () => {
    expect(stableStringify({ a: 1, b: { c: 2, d: 3 } }, 0)).toBe(stableStringify({ b: { d: 3, c: 2 }, a: 1 }, 0));
    expect(stableStringify({ b: 1, a: 2 }, 0)).toBe('{"a":2,"b":1}');
  });

  it('keeps a "__proto__" key as data', () => {
    const obj = JSON.parse('{"__proto__": {"x": 1}, "a": 1}') as unknown;
    expect(JSON.parse(serializeScene(obj))).toEqual(obj);
    expect(serializeScene(obj)).toContain('"__proto__"');
  });

  it('round-trips every example scene: open, save, open gives the same document and the same text', () => {
    for (const name of ['plaza', 'conversation', 'theatre'] as const) {
      const first = openText(exampleText(name), `${name}.json`, validation);
      if (!first.ok) throw new Error(name);
      const text = serializeScene(first.doc);
      const again = openText(text, `${name}.json`, validation);
      expect(again.ok && again.doc, name).toEqual(first.doc);
      expect(again.ok && serializeScene(again.doc), name).toBe(text);
      // nothing dropped: the text parses back to exactly the document
      expect(JSON.parse(text), name).toEqual(first.doc);
    }
  });
});

describe('newScene', () => {
  it('is a valid scene with one character of the default type on a ground plane', () => {
    const doc = newScene();
    const r = openText(serializeScene(doc), 'new.json', validation);
    expect(r.diagnostics).toEqual([]);
    expect(doc.characters).toHaveLength(1);
    expect(doc.characters[0].type).toBe(doc.characterTypes[0].id);
    expect(doc.characterTypes[0].id).toBe('default-humanoid');
    expect(doc.environment?.ground).toMatchObject({ min: [-5, -5], max: [5, 5] });
  });

  it('gives a fresh document each time', () => {
    const a = newScene(), b = newScene();
    expect(a).toEqual(b);
    expect(a.characterTypes[0].posegraph).not.toBe(b.characterTypes[0].posegraph);
  });
});
