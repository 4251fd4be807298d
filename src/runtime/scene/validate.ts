/**
 * Scene document validation, in the order a loader needs it, never throwing: migrations
 * (`scene/version`), the schema (`scene/schema`, `scene/unknown-field`), the world section
 * (core: pose graphs, capabilities, character types, ids), then behavior: the trees as one
 * library, the smart objects' affordances, then every reference between the parts: personal
 * trees, events and triggers name trees the scene defines, give only their parameters, and
 * name characters that exist (`scene/unknown-reference`); each tree's actors, objects and
 * clips resolve in the scene (`behavior/unknown-*`, naming the node). Every diagnostic's path
 * is the JSON path of what it is about (format it with `jsonPath`).
 */
import { validateSmartObjects, createObjectWorld } from '../../behavior/objects/index.ts';
import { createStageConditions, stageSceneRefs } from '../../behavior/stage/index.ts';
import { checkTreeReferences, validateTreeLibrary, type ArgValue, type BehaviorTreeDef, type NodeTypeRegistry, type TreeArgs, type TreeLibrary } from '../../behavior/tree/index.ts';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { diagnostic, hasErrors, type Diagnostic } from '../../core/diagnostics/index.ts';
import { sceneSchemaDiagnostics, validateWorldScene, type WorldSceneDef } from '../../core/scene/index.ts';
import { migrateScene } from './migrations/index.ts';
import { SceneDocumentSchema, type SceneDocument } from './schema.ts';

/** What validation checks against. */
export interface SceneValidationOptions {
  /** Choreographers, filters and probes of pose graphs. */
  readonly registry: PoseNodeRegistry;
  /** Behavior tree node types. */
  readonly nodes: NodeTypeRegistry;
  /** Whether a character can play a clip (gesture names); omit to skip clip checks. */
  readonly hasClip?: (actor: string | undefined, clip: string) => boolean;
}

/** The outcome. `migratedFrom` is the version the document was written in when older. */
export type SceneDocumentValidation =
  | { readonly ok: true; readonly scene: SceneDocument; readonly library: TreeLibrary; readonly diagnostics: readonly Diagnostic[]; readonly migratedFrom?: number }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** The world section of a parsed document: what core's createWorld takes. */
export function worldSceneOf(doc: SceneDocument): WorldSceneDef {
  return {
    seed: doc.seed,
    characterTypes: doc.characterTypes,
    characters: doc.characters.map(({ tags: _t, personal: _p, ...c }) => c),
    ...(doc.environment !== undefined ? { environment: doc.environment } : {}),
  };
}

type Path = (string | number)[];

/** Tree arguments the tree does not declare. */
function extraArgs(tree: BehaviorTreeDef, args: object, path: Path, what: string): Diagnostic[] {
  return Object.keys(args).filter((k) => !Object.hasOwn(tree.params, k))
    .map((k) => diagnostic('scene/unknown-reference', [...path, k], `${what} gives "${k}", which tree "${tree.id}" does not declare`));
}

/** Validates any value as a scene document. */
export function validateSceneDocument(input: unknown, opts: SceneValidationOptions): SceneDocumentValidation {
  const migrated = migrateScene(input);
  if (!migrated.ok) return migrated;
  const parsed = SceneDocumentSchema.safeParse(migrated.doc);
  if (!parsed.success) return { ok: false, diagnostics: sceneSchemaDiagnostics(parsed.error) };
  const doc = parsed.data;
  const out: Diagnostic[] = [...validateWorldScene(worldSceneOf(doc), opts.registry).diagnostics];
  const lib = validateTreeLibrary(doc.trees, { registry: opts.nodes, conditions: createStageConditions(() => undefined) });
  for (const d of lib.diagnostics) out.push({ ...d, path: ['trees', ...d.path] });
  for (const d of validateSmartObjects(doc.smartObjects).diagnostics) out.push({ ...d, path: ['smartObjects', ...d.path] });
  const library: TreeLibrary = lib.ok ? lib.library : Object.fromEntries(doc.trees.map((t) => [t.id, t]));
  const treeIndex = new Map(doc.trees.map((t, i) => [t.id, i] as const));
  const actors = doc.characters.map((c) => c.id);
  const actorSet = new Set(actors);
  const refs = stageSceneRefs(createObjectWorld(doc.smartObjects), actors, opts.hasClip);
  const ref = (kind: string, id: string, path: Path): void => {
    out.push(diagnostic('scene/unknown-reference', path, `no ${kind} "${id}" in the scene`));
  };
  /** A tree use: the tree exists, the args are its params, its references resolve. */
  const use = (treeId: string, args: object, path: Path, treePath: Path, what: string, owner?: string): void => {
    const tree = library[treeId];
    if (tree === undefined) { ref('tree', treeId, treePath); return; }
    out.push(...extraArgs(tree, args, path, what));
    if (!lib.ok) return;
    // a value the use gives is reported where it gives it; a literal in a node, in the tree
    for (const d of checkTreeReferences(tree, { registry: opts.nodes, scene: refs, library, args: args as TreeArgs, ...(owner !== undefined ? { owner } : {}) })) {
      const given = d.path[0] === 'args' && Object.hasOwn(args, d.path[1]);
      out.push({ ...d, path: given ? [...path, ...d.path.slice(1)] : ['trees', treeIndex.get(treeId) ?? -1, ...d.path], message: `${what}: ${d.message}` });
    }
  };
  doc.characters.forEach((c, i) => {
    if (c.personal !== undefined) use(c.personal.tree, c.personal.args, ['characters', i, 'personal', 'args'], ['characters', i, 'personal', 'tree'], `character "${c.id}"'s personal tree`, c.id);
  });
  const eventUse = (ev: SceneDocument['events'][number], path: Path, what: string): void => {
    const args: { [k: string]: ArgValue } = { ...(ev.args as { [k: string]: ArgValue }) };
    ev.bindings.forEach((b, j) => {
      if ('actor' in b) {
        if (!actorSet.has(b.actor)) ref('character', b.actor, [...path, 'bindings', j, 'actor']);
        else args[b.param] = b.actor;
      } else if (typeof b.near === 'string' && !actorSet.has(b.near)) ref('character', b.near, [...path, 'bindings', j, 'near']);
    });
    const bound = ev.bindings.flatMap((b) => ('actor' in b ? [b.param] : b.params));
    const tree = library[ev.tree];
    if (tree !== undefined) out.push(...extraArgs(tree, Object.fromEntries(bound.map((k) => [k, true])), [...path, 'bindings'], what));
    // actors bound by a query are only known at run time; the check sees the explicit ones
    use(ev.tree, args, [...path, 'args'], [...path, 'tree'], what);
  };
  doc.events.forEach((ev, i) => eventUse(ev, ['events', i], `event "${ev.id}"`));
  doc.triggers.forEach((t, i) => {
    eventUse(t.event, ['triggers', i, 'event'], `trigger "${t.id}"`);
    if (t.kind === 'proximity') for (const k of ['a', 'b'] as const) if (!actorSet.has(t[k])) ref('character', t[k], ['triggers', i, k]);
  });
  doc.props.forEach((p, i) => {
    if (p.attachedTo !== undefined && !actorSet.has(p.attachedTo.actor)) ref('character', p.attachedTo.actor, ['props', i, 'attachedTo', 'actor']);
  });
  const ids = new Map<string, string>();
  const unique = (kind: string, id: string, path: Path): void => {
    const seen = ids.get(id);
    if (seen !== undefined) out.push(diagnostic('scene/duplicate-id', path, `${kind} "${id}" has the id of a ${seen}`));
    else ids.set(id, kind);
  };
  doc.smartObjects.forEach((o, i) => unique('smart object', o.id, ['smartObjects', i, 'id']));
  doc.props.forEach((p, i) => unique('prop', p.id, ['props', i, 'id']));
  const eventIds = new Set<string>();
  doc.events.forEach((e, i) => {
    if (eventIds.has(e.id)) out.push(diagnostic('scene/duplicate-id', ['events', i, 'id'], `two events have the id "${e.id}"`));
    eventIds.add(e.id);
  });
  if (hasErrors(out)) return { ok: false, diagnostics: out };
  return { ok: true, scene: doc, library, diagnostics: out, ...(migrated.from !== null && migrated.from < doc.schemaVersion ? { migratedFrom: migrated.from } : {}) };
}
