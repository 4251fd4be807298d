/**
 * The behavior library of public/assets/behavior: every tree document validates as a
 * library (validateTreeLibrary with the standard node registry and the stage's conditions),
 * every event document parses (EventDefSchema) and names a tree and its parameters, and every
 * tree's and event's references (actors, objects by id or kind, gesture clips) resolve in a
 * sample scene (checkTreeReferences over stageSceneRefs). The README lists every document.
 * Negative checks show the reference check can fail.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BUILTIN_GESTURE_NAMES } from '../../../src/assets/clips/index.ts';
import { createObjectWorld, phone, theatreRow } from '../../../src/behavior/objects/index.ts';
import { EventDefSchema } from '../../../src/behavior/scheduler/index.ts';
import { createStageConditions, stageSceneRefs } from '../../../src/behavior/stage/index.ts';
import {
  checkTreeReferences, createNodeRegistry, validateTreeLibrary, type ArgValue, type BehaviorTreeDef, type TreeArgs,
} from '../../../src/behavior/tree/index.ts';

const dir = new URL('../../../public/assets/behavior/', import.meta.url);
const load = (sub: string): { file: string; doc: unknown }[] =>
  readdirSync(new URL(`${sub}/`, dir)).filter((f) => f.endsWith('.json')).sort()
    .map((file) => ({ file, doc: JSON.parse(readFileSync(new URL(`${sub}/${file}`, dir), 'utf8')) as unknown }));

const registry = createNodeRegistry();
const conditions = createStageConditions(() => [0, 0, 0]);
const trees = load('trees');
const events = load('events');
const actors = ['ann', 'bob', 'cat'];
const objects = createObjectWorld([theatreRow('row1', 10), phone('phone', 'ann')]);
const scene = stageSceneRefs(objects, actors, (_a, clip) => (BUILTIN_GESTURE_NAMES as readonly string[]).includes(clip));

function library(): Record<string, BehaviorTreeDef> {
  const v = validateTreeLibrary(trees.map((t) => t.doc), { registry, conditions });
  if (!v.ok) throw new Error(v.diagnostics.map((d) => `${d.path.join('.')}: ${d.message}`).join('\n'));
  return v.library;
}


/** Sample actors for a tree's actor params without a default: ann, bob, cat in order. */
function sampleArgs(tree: BehaviorTreeDef, given: TreeArgs = {}): TreeArgs {
  const out: Record<string, ArgValue> = { ...given };
  let k = 0;
  for (const [name, p] of Object.entries(tree.params)) if (p.type === 'actor' && out[name] === undefined) out[name] = actors[k++ % actors.length];
  return out;
}

describe('the behavior library documents', () => {
  it('every tree validates as one library, with the file named after its id', () => {
    const lib = library();
    expect(Object.keys(lib).sort()).toEqual(trees.map((t) => t.file.replace(/\.json$/, '')).sort());
    expect(Object.keys(lib)).toEqual(expect.arrayContaining(['conversation', 'hand-over', 'chase', 'flee', 'find-seat', 'wander', 'phone-wander', 'phone-call', 'idle']));
  });

  it('every tree\'s references resolve in the sample scene', () => {
    const lib = library();
    for (const tree of Object.values(lib)) {
      const d = checkTreeReferences(tree, { registry, scene, library: lib, args: sampleArgs(tree), owner: 'ann' });
      expect(d.map((x) => `${tree.id}: ${x.message}`)).toEqual([]);
    }
  });

  it('every event parses, names a library tree, gives only its parameters and resolves in the scene', () => {
    const lib = library();
    expect(events.length).toBeGreaterThanOrEqual(5);
    for (const { file, doc } of events) {
      const p = EventDefSchema.safeParse(doc);
      expect(p.success, file).toBe(true);
      if (!p.success) continue;
      const tree = lib[p.data.tree];
      expect(tree, `${file}: tree ${p.data.tree}`).toBeDefined();
      const bound = p.data.bindings.flatMap((b) => ('actor' in b ? [b.param] : b.params));
      for (const k of [...Object.keys(p.data.args), ...bound]) expect(Object.keys(tree.params), `${file}: ${k}`).toContain(k);
      const d = checkTreeReferences(tree, { registry, scene, library: lib, args: sampleArgs(tree, p.data.args as TreeArgs), owner: 'ann' });
      expect(d.map((x) => `${file}: ${x.message}`)).toEqual([]);
    }
  });

  it('the reference check fails for a clip, an object or a kind the scene lacks', () => {
    const lib = library();
    const bad = (tree: BehaviorTreeDef, args: TreeArgs) => checkTreeReferences(tree, { registry, scene, library: lib, args: sampleArgs(tree, args), owner: 'ann' }).map((d) => d.code);
    expect(bad(lib['find-seat'], { seats: 'sofa' })).toEqual(['behavior/unknown-object']);
    expect(bad(lib['hand-over'], { item: 'keys' })).toEqual(['behavior/unknown-object']);
    const noPhoneClip = stageSceneRefs(objects, actors, (_a, clip) => clip !== 'phone-to-ear');
    expect(checkTreeReferences(lib['phone-wander'], { registry, scene: noPhoneClip, library: lib, owner: 'ann' }).map((d) => d.code)).toEqual(['behavior/unknown-clip']);
  });

  it('the README lists every tree and event file', () => {
    const readme = readFileSync(new URL('README.md', dir), 'utf8');
    for (const t of trees) expect(readme, t.file).toContain(`trees/${t.file}`);
    for (const e of events) expect(readme, e.file).toContain(`events/${e.file}`);
  });
});
