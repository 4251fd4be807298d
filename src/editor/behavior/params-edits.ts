/**
 * Edits of a tree's declared parameters (typed: actor, point, object, string, number, each
 * with an optional default and description) as change objects relative to the tree
 * document: add or replace one, remove one, rename one (every `"$old"` in the nodes'
 * arguments follows), change the description. Removing a parameter leaves its `$name`
 * uses in place, where validation shows them as unbound.
 */
import type { ArgJson, ParamType, TreeParamDef } from '../../behavior/tree/index.ts';
import { cloneJson, type DocChange } from './doc-change.ts';
import { treeParams, type EditRefused, type TreeDocument } from './tree-document.ts';
import type { EditResult } from './tree-edits.ts';
import { nodeDocPath, walkTree } from './tree-paths.ts';

/** The names a parameter may have (the tree schema's rule). */
export const PARAM_NAME = /^[A-Za-z_][A-Za-z0-9_]*$/;

/** The parameter types, in the order the editor offers them. */
export const PARAM_TYPES: readonly ParamType[] = ['actor', 'point', 'object', 'string', 'number'];

function refuse(reason: string): EditRefused {
  return { ok: false, reason };
}

function paramNameRefusal(name: string): string | null {
  if (!PARAM_NAME.test(name) || name.length > 64) return `${JSON.stringify(name)} is not a parameter name (a letter or _, then letters, digits or _)`;
  return null;
}

/** Adds parameter `name`, or replaces its declaration. */
export function setTreeParam(tree: TreeDocument, name: string, def: TreeParamDef): EditResult {
  const why = paramNameRefusal(name);
  if (why !== null) return refuse(why);
  const value = cloneJson(def);
  const exists = tree.params !== undefined && Object.hasOwn(tree.params, name);
  const label = `${exists ? 'Edit' : 'Add'} parameter ${name}`;
  if (tree.params === undefined) return { ok: true, changes: [{ op: 'set', path: ['params'], value: { [name]: value } }], label };
  return { ok: true, changes: [{ op: 'set', path: ['params', name], value, ...(exists ? { previous: tree.params[name] } : {}) }], label };
}

/** Removes parameter `name` (its `$name` uses stay, and show as unbound). */
export function removeTreeParam(tree: TreeDocument, name: string): EditResult {
  const params = treeParams(tree);
  if (!Object.hasOwn(params, name)) return refuse(`no parameter ${JSON.stringify(name)}`);
  const rest = { ...params };
  delete rest[name];
  return { ok: true, changes: [{ op: 'set', path: ['params'], value: rest, previous: params }], label: `Remove parameter ${name}` };
}

/** `value` with every `"$from"` string, at any depth, replaced by `"$to"`; the same object when none is. */
function renameRefs(value: ArgJson, from: string, to: string): ArgJson {
  if (value === `$${from}`) return `$${to}`;
  if (Array.isArray(value)) {
    const out = value.map((v) => renameRefs(v, from, to));
    return out.some((v, i) => v !== value[i]) ? out : value;
  }
  if (value !== null && typeof value === 'object') {
    let changed = false;
    const out: { [k: string]: ArgJson } = {};
    for (const k of Object.keys(value)) {
      out[k] = renameRefs(value[k], from, to);
      if (out[k] !== value[k]) changed = true;
    }
    return changed ? out : value;
  }
  return value;
}

/** Renames parameter `from` to `to`, in place in the declaration order; every `"$from"` in the nodes follows. */
export function renameTreeParam(tree: TreeDocument, from: string, to: string): EditResult {
  const params = treeParams(tree);
  if (!Object.hasOwn(params, from)) return refuse(`no parameter ${JSON.stringify(from)}`);
  const why = paramNameRefusal(to);
  if (why !== null) return refuse(why);
  if (to === from) return refuse('the name is unchanged');
  if (Object.hasOwn(params, to)) return refuse(`the tree already has a parameter ${JSON.stringify(to)}`);
  const renamed: { [k: string]: TreeParamDef } = {};
  for (const k of Object.keys(params)) renamed[k === from ? to : k] = params[k];
  const changes: DocChange[] = [{ op: 'set', path: ['params'], value: renamed, previous: params }];
  walkTree(tree.root, (node, path) => {
    for (const port of Object.keys(node.args ?? {})) {
      const before = (node.args as { [k: string]: ArgJson })[port];
      const after = renameRefs(before, from, to);
      if (after !== before) changes.push({ op: 'set', path: [...nodeDocPath(path), 'args', port], value: after, previous: before });
    }
  });
  return { ok: true, changes, label: `Rename parameter ${from} to ${to}` };
}

/** The declaration of a parameter retyped: the default is dropped (it would not fit), the description kept. */
export function retypeParam(def: TreeParamDef, type: ParamType): TreeParamDef {
  return { type, ...(def.description !== undefined ? { description: def.description } : {}) } as TreeParamDef;
}

/** Sets (or, undefined or empty, clears) the tree's description. */
export function setTreeDescription(tree: TreeDocument, description: string | undefined): EditResult {
  const next = description === undefined || description === '' ? undefined : description;
  if (next === tree.description) return refuse('the description is unchanged');
  if (next === undefined) {
    const rest: { [k: string]: unknown } = { ...tree };
    delete rest.description;
    return { ok: true, changes: [{ op: 'set', path: [], value: rest, previous: tree }], label: 'Clear the tree description' };
  }
  return {
    ok: true, label: 'Edit the tree description',
    changes: [{ op: 'set', path: ['description'], value: next, ...(tree.description !== undefined ? { previous: tree.description } : {}) }],
  };
}
