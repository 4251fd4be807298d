/**
 * The app's edits of the scene document: graph-relative changes under their document's path,
 * a slider's default under one merge key per drag, a character's field, a new event that
 * validates once its roles have actors.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { applyTransaction } from '../../../src/editor/document/index.ts';
import { characterFieldTransaction, freshId, newEventTransaction, paramSliderTransaction, prefixChanges } from '../../../src/editor/app/doc-edits.ts';
import { validateSceneDocument, type SceneDocument, type StandardEnv } from '../../../src/runtime/scene/index.ts';
import { quietConversation, standardEnv } from './fixtures.ts';

let env: StandardEnv;
let doc: SceneDocument;
beforeAll(async () => {
  env = await standardEnv();
  doc = quietConversation(env);
});

describe('document edits', () => {
  it('puts relative changes under a prefix', () => {
    expect(prefixChanges(['trees', 1], [{ op: 'set', path: ['root', 'type'], value: 'selector' }]))
      .toEqual([{ op: 'set', path: ['trees', 1, 'root', 'type'], value: 'selector' }]);
  });

  it('makes a slider move one edit of the default, merged per drag', () => {
    const tx = paramSliderTransaction(doc, 0, 'wg', 0.25, 7)!;
    expect(tx.mergeKey).toBe(`param:${doc.characterTypes[0].id}:wg#7`);
    const next = applyTransaction(doc, tx.changes).doc as SceneDocument;
    expect(next.characterTypes[0].posegraph.params.wg.default).toBe(0.25);
    expect(paramSliderTransaction(doc, 0, 'nope', 1, 1)).toBeNull();
  });

  it('sets a character field, and removes one with undefined', () => {
    const tx = characterFieldTransaction(doc, 'bob', 'personal', undefined)!;
    const next = applyTransaction(doc, tx.changes).doc as SceneDocument;
    expect(next.characters[1].personal).toBeUndefined();
    expect('personal' in next.characters[1]).toBe(false);
    expect(characterFieldTransaction(doc, 'zed', 'heading', 1)).toBeNull();
  });

  it('adds an event with a fresh id that validates, its roles bound later', () => {
    const { tx, id } = newEventTransaction(doc, 'conversation');
    expect(id).toBe('conversation2');
    const next = applyTransaction(doc, tx.changes).doc as SceneDocument;
    const v = validateSceneDocument(next, env.validation);
    expect(v.ok).toBe(true);
    expect(next.events.map((e) => e.id)).toEqual(['conversation', 'conversation2']);
    expect(freshId('idle', [{ id: 'idle' }, { id: 'idle2' }])).toBe('idle3');
  });
});
