/**
 * The scene document: migrations against the golden file of each version, unknown fields
 * and versions reported at their JSON path, and every cross-reference check between the
 * world, the behavior trees, events, triggers, smart objects and props (one test per code).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createNodeRegistry } from '../../../src/behavior/tree/index.ts';
import { phone } from '../../../src/behavior/objects/index.ts';
import { createDemoScene, createStandardRegistry } from '../../../src/choreographers/index.ts';
import { jsonPath } from '../../../src/core/diagnostics/index.ts';
import { migrateScene, SCENE_SCHEMA_VERSION, validateSceneDocument } from '../../../src/runtime/scene/index.ts';

const GOLDEN = 'src/runtime/scene/migrations/golden';
const golden = (v: number): unknown => JSON.parse(readFileSync(`${GOLDEN}/v${v}.json`, 'utf8'));
const opts = { registry: createStandardRegistry(), nodes: createNodeRegistry() };
const wait = { kind: 'behavior-tree', schemaVersion: 1, id: 'stand', params: { who: { type: 'actor' }, n: { type: 'number', default: 1 } }, root: { type: 'wait', args: { duration: '$n' } } };
const greet = { kind: 'behavior-tree', schemaVersion: 1, id: 'greet', params: { a: { type: 'actor' }, item: { type: 'object', default: 'phone' } }, root: { type: 'useAffordance', args: { object: '$item', affordance: 'take', actor: '$a' } } };
/** A valid version 2 document with behavior. */
function doc(): Record<string, unknown> & { characters: Record<string, unknown>[] } {
  const w = createDemoScene(4);
  return {
    kind: 'adapt-scene', schemaVersion: 2, ...w,
    characters: [...w.characters, { id: 'bo', type: 'demo-humanoid', tags: ['friend'], personal: { tree: 'stand', args: { n: 2 } } }] as Record<string, unknown>[],
    trees: [wait, greet], smartObjects: [phone('phone', 'ada')],
    props: [{ id: 'ball', kind: 'ball', attachedTo: { actor: 'bo', joint: 'rightHand' } }],
    events: [{ id: 'greet', tree: 'greet', bindings: [{ param: 'a', actor: 'bo' }] }],
    triggers: [{ id: 't', kind: 'proximity', a: 'ada', b: 'bo', distance: 2, event: { id: 'e', tree: 'stand' } }],
    camera: { position: [0, 2, 5], target: [0, 1, 0] },
  };
}
const codes = (input: unknown) => {
  const v = validateSceneDocument(input, opts);
  return v.diagnostics.map((d) => `${d.code} ${jsonPath(d.path)}`);
};

describe('scene document versions', () => {
  it('has a golden file for every version, and each migrates to the current golden', () => {
    const versions = readdirSync(GOLDEN).map((f) => Number(/^v(\d+)\.json$/.exec(f)?.[1])).sort((a, b) => a - b);
    expect(versions).toEqual(Array.from({ length: SCENE_SCHEMA_VERSION }, (_, i) => i + 1));
    for (const v of versions) {
      const m = migrateScene(golden(v));
      expect(m.ok).toBe(true);
      if (m.ok) expect(m.doc, `v${v}`).toEqual(golden(SCENE_SCHEMA_VERSION));
    }
    const r = validateSceneDocument(golden(1), opts);
    expect(r.ok && r.migratedFrom).toBe(1);
    expect(validateSceneDocument(golden(SCENE_SCHEMA_VERSION), opts).ok).toBe(true);
  });

  it('refuses a newer or a non-integer version, saying why', () => {
    const v = validateSceneDocument({ ...doc(), schemaVersion: 99 }, opts);
    expect(v.ok).toBe(false);
    expect(v.diagnostics[0].code).toBe('scene/version');
    expect(v.diagnostics[0].message).toContain('newer');
    expect(codes({ ...doc(), schemaVersion: 1.5 })).toEqual(['scene/version $.schemaVersion']);
  });
});

describe('scene document validation', () => {
  it('accepts a document with behavior and fills its defaults', () => {
    const v = validateSceneDocument(doc(), opts);
    expect(v.diagnostics).toEqual([]);
    expect(v.ok && v.scene.characters[0].tags).toEqual([]);
    expect(v.ok && v.scene.camera?.fov).toBe(45);
    expect(v.ok && Object.keys(v.library)).toEqual(['stand', 'greet']);
  });

  it('reports unknown fields at their JSON path, never drops them', () => {
    const d = doc();
    d.characters[1].colour = 'red';
    expect(codes({ ...d, lights: [] })).toEqual(['scene/unknown-field $.characters[1].colour', 'scene/unknown-field $.lights']);
  });

  it('says where a schema mismatch is', () => {
    const d = doc();
    (d.characters[1] as { position: unknown }).position = [0, 'up', 0];
    expect(codes(d)).toEqual(['scene/schema $.characters[1].position[1]']);
  });

  it('reports references to trees, characters and args the scene does not define', () => {
    const d = doc();
    d.characters[1].personal = { tree: 'dance' };
    d.events = [{ id: 'greet', tree: 'greet', args: { colour: 1 }, bindings: [{ param: 'a', actor: 'zed' }] }];
    d.triggers = [{ id: 't', kind: 'proximity', a: 'ada', b: 'cy', distance: 2, event: { id: 'e', tree: 'nope' } }];
    d.props = [{ id: 'ball', kind: 'ball', attachedTo: { actor: 'zed', joint: 'head' } }];
    expect(codes(d)).toEqual([
      'scene/unknown-reference $.characters[1].personal.tree',
      'scene/unknown-reference $.events[0].bindings[0].actor',
      'scene/unknown-reference $.events[0].args.colour',
      'scene/unknown-reference $.triggers[0].event.tree',
      'scene/unknown-reference $.triggers[0].b',
      'scene/unknown-reference $.props[0].attachedTo.actor',
    ]);
  });

  it('checks what trees refer to, with the values the scene binds', () => {
    const d = doc();
    d.events = [{ id: 'greet', tree: 'greet', args: { item: 'keys' }, bindings: [{ param: 'a', actor: 'bo' }] }];
    expect(codes(d)).toEqual(['behavior/unknown-object $.events[0].args.item']);
    // a literal in a node is reported in the tree that holds it
    d.events = [{ id: 'greet', tree: 'greet', bindings: [{ param: 'a', actor: 'bo' }] }];
    d.trees = [wait, { ...greet, root: { type: 'useAffordance', args: { object: 'sofa', affordance: 'sit', actor: '$a' } } }];
    expect(codes(d)).toEqual(['behavior/unknown-object $.trees[1].root.args.object']);
  });

  it('reports duplicate ids among objects and props, and among events', () => {
    const d = doc();
    d.props = [{ id: 'phone', kind: 'ball' }];
    d.events = [{ id: 'x', tree: 'stand' }, { id: 'x', tree: 'stand' }];
    expect(codes(d)).toEqual(['scene/duplicate-id $.props[0].id', 'scene/duplicate-id $.events[1].id']);
  });

  it('passes on the diagnostics of the world section and of trees and objects, under their paths', () => {
    const d = doc();
    d.characters[1].type = 'ghost';
    d.trees = [wait, { ...greet, root: { type: 'teleport' } }];
    d.smartObjects = [{ id: 'phone', kind: 'phone', affordances: { take: { start: 'nowhere', states: { done: { end: 'success' } } } } }];
    const c = codes(d);
    expect(c).toContain('scene/unknown-type $.characters[1].type');
    expect(c.some((x) => x.startsWith('behavior/unknown-node $.trees[1]'))).toBe(true);
    expect(c.some((x) => x.includes('$.smartObjects[0]'))).toBe(true);
  });

  it('formats paths as JSON paths', () => {
    expect(jsonPath([])).toBe('$');
    expect(jsonPath(['a', 0, 'b c', "it's"])).toBe("$.a[0]['b c']['it\\'s']");
  });
});
