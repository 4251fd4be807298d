/**
 * The scene the editor runs: solo and mute applied to every pose graph, and the keys that
 * tell which edits the runtime reads (a move), which only move parameter defaults (a slider)
 * and which it never reads (title, camera, node positions).
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { applyChange } from '../../../src/editor/document/index.ts';
import { changedParamDefaults, prepareRunnable, runnableDocument, runtimeKey, structureKey } from '../../../src/editor/app/runnable-scene.ts';
import type { SceneDocument, StandardEnv } from '../../../src/runtime/scene/index.ts';
import { quietConversation, standardEnv } from './fixtures.ts';

let env: StandardEnv;
let doc: SceneDocument;
beforeAll(async () => {
  env = await standardEnv();
  doc = quietConversation(env);
});
const set = (d: SceneDocument, path: (string | number)[], value: unknown): SceneDocument => applyChange(d, { op: 'set', path, value }) as SceneDocument;

describe('runnable scene', () => {
  it('runs the effective graph: a muted choreographer enters its blends at weight 0, and no flag reaches the runtime', () => {
    const muted = set(doc, ['characterTypes', 0, 'posegraph', 'layout'], { gesture: { x: 1, y: 2, mute: true } });
    const graph = runnableDocument(muted).characterTypes[0].posegraph;
    expect(graph.edges.find((e) => e.from === 'gesture')?.weight).toBe(0);
    expect(JSON.stringify(graph.layout ?? {})).not.toContain('mute');
    expect(runnableDocument(doc)).toEqual(doc);
  });

  it('ignores what the runtime never reads and tells a default change from a structural one', () => {
    const renamed = set(set(set(doc, ['title'], 'Other'), ['camera'], { position: [1, 2, 3], target: [0, 0, 0], fov: 30 }),
      ['characterTypes', 0, 'posegraph', 'layout'], { gaze: { x: 5, y: 6 } });
    expect(runtimeKey(renamed)).toBe(runtimeKey(doc));
    const slid = set(doc, ['characterTypes', 0, 'posegraph', 'params', 'wg', 'default'], 0.5);
    expect(runtimeKey(slid)).not.toBe(runtimeKey(doc));
    expect(structureKey(slid)).toBe(structureKey(doc));
    expect(changedParamDefaults(doc, slid)).toEqual([{ typeId: doc.characterTypes[0].id, name: 'wg', value: 0.5 }]);
    const moved = set(doc, ['characters', 0, 'heading'], 0);
    expect(structureKey(moved)).not.toBe(structureKey(doc));
  });

  it('validates the runnable form: errors by JSON path, a library for a valid one', () => {
    const ok = prepareRunnable(doc, env.validation);
    expect(ok.ok && Object.keys(ok.library).sort()).toEqual(['conversation', 'idle']);
    const bad = prepareRunnable(set(doc, ['characters', 1, 'type'], 'nobody'), env.validation);
    expect(bad.ok).toBe(false);
    expect(bad.diagnostics.some((d) => d.severity === 'error' && d.path[0] === 'characters' && d.path[1] === 1)).toBe(true);
  });
});
