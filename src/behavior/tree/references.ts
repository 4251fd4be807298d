/**
 * Load-time checks of what a tree refers to in a scene: actor ids, object ids and clip
 * names, in literal arguments and in the values bound to parameters (the tree's arguments
 * and defaults, and subtree call arguments). A tree that names something the scene lacks is
 * refused with a diagnostic naming the node (`behavior/unknown-actor`,
 * `behavior/unknown-object`, `behavior/unknown-clip`). Run after `validateBehaviorTree`.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { resolveArg, type TreeArgs } from './instantiate.ts';
import type { PortSpec } from './ports.ts';
import type { NodeTypeRegistry } from './registry.ts';
import type { BehaviorTreeDef, TreeNodeDef } from './schema.ts';
import type { ArgValue } from './task-runner.ts';
import type { TreeLibrary } from './validate.ts';

/** What the scene holds, as the checks need it. */
export interface SceneRefs {
  hasActor(id: string): boolean;
  hasObject(id: string): boolean;
  /** Whether `actor` (undefined: the tree's owner) can play clip `clip`; omit to skip clip checks. */
  hasClip?(actor: string | undefined, clip: string): boolean;
}

/** What the reference check needs. */
export interface ReferenceCheckOptions {
  readonly registry: NodeTypeRegistry;
  readonly scene: SceneRefs;
  readonly library?: TreeLibrary;
  /** Values for the tree's parameters (defaults fill the rest). */
  readonly args?: TreeArgs;
  /** The tree's owner, for clip checks of leaves without an `actor` argument. */
  readonly owner?: string;
}

type Path = (string | number)[];

interface Walk {
  readonly opts: ReferenceCheckOptions;
  readonly out: Diagnostic[];
  /** Tree ids being walked, to stop on a cycle (validation reports those). */
  readonly stack: string[];
}

const q = JSON.stringify;

/** Checks one resolved value against a port; `where` names the node for the message. */
function checkValue(w: Walk, path: Path, where: string, port: PortSpec, value: ArgValue, actor: string | undefined): void {
  if (typeof value !== 'string') return;
  const { scene } = w.opts;
  if (port.type === 'actor' && !scene.hasActor(value)) {
    w.out.push(diagnostic('behavior/unknown-actor', path, `${where}: no actor ${q(value)} in the scene`));
  } else if (port.type === 'object' && !scene.hasObject(value)) {
    w.out.push(diagnostic('behavior/unknown-object', path, `${where}: no object ${q(value)} in the scene`));
  } else if (port.type === 'target' && !scene.hasActor(value) && !scene.hasObject(value)) {
    w.out.push(diagnostic('behavior/unknown-object', path, `${where}: no actor or object ${q(value)} in the scene`));
  } else if (port.clip === true && scene.hasClip !== undefined && !scene.hasClip(actor, value)) {
    w.out.push(diagnostic('behavior/unknown-clip', path, `${where}: ${actor !== undefined ? `actor ${q(actor)}` : 'the owner'} has no clip ${q(value)}`));
  }
}

/**
 * The environment of a tree: bound values over defaults; actor and object values are
 * checked where `path` gives a path (null: already checked where the value came from).
 */
function bindEnv(w: Walk, tree: BehaviorTreeDef, bound: TreeArgs, path: (k: string, given: boolean) => Path | null, where: string): TreeArgs {
  const env: { [k: string]: ArgValue } = {};
  for (const k of Object.keys(tree.params)) {
    const param = tree.params[k];
    const given = bound[k] !== undefined && bound[k] !== null;
    const v = given ? bound[k] : (param.default as ArgValue | undefined);
    if (v === undefined) continue;
    env[k] = v;
    const at = path(k, given);
    if (at !== null && (param.type === 'actor' || param.type === 'object')) {
      checkValue(w, at, `${where} parameter ${q(k)}`, { type: param.type, description: '' }, v, undefined);
    }
  }
  return env;
}

function walkNode(w: Walk, tree: BehaviorTreeDef, node: TreeNodeDef, env: TreeArgs, path: Path, report: Path | null, owner: string | undefined): void {
  const spec = w.opts.registry[node.type];
  if (spec === undefined) return;
  const raw = node.args ?? {};
  const where = `${report !== null ? `tree ${q(tree.id)}, ` : ''}${node.type}${node.id !== undefined ? ` ${q(node.id)}` : ''}`;
  const actorArg = raw.actor !== undefined ? resolveArg(raw.actor, env) : null;
  const actor = typeof actorArg === 'string' ? actorArg : owner;
  for (const k of Object.keys(raw)) {
    const port = spec.ports[k];
    if (port === undefined || spec.isSubtree === true) continue;
    // A $name already checked where its value was bound is checked again here only for clips.
    const isRef = typeof raw[k] === 'string' && (raw[k] as string).startsWith('$');
    if (isRef && port.clip !== true) continue;
    checkValue(w, report ?? [...path, 'args', k], where, port, resolveArg(raw[k], env), actor);
  }
  if (spec.isSubtree === true && typeof raw.tree === 'string') {
    const callee = w.opts.library?.[raw.tree] ?? (raw.tree === tree.id ? tree : undefined);
    if (callee !== undefined && !w.stack.includes(callee.id)) {
      const boundRaw = raw.args;
      const bound = boundRaw !== null && typeof boundRaw === 'object' && !Array.isArray(boundRaw)
        ? resolveArg(boundRaw, env) as { [k: string]: ArgValue } : {};
      const at = report ?? path;
      const literal = (k: string): boolean => {
        const r = (boundRaw as { [k: string]: unknown } | null)?.[k];
        return !(typeof r === 'string' && r.startsWith('$'));
      };
      const calleeEnv = bindEnv(w, callee, bound, (k, given) => {
        if (!given) return at;
        if (!literal(k)) return null;
        return report === null ? [...path, 'args', 'args', k] : at;
      }, `tree ${q(callee.id)}`);
      w.stack.push(callee.id);
      walkNode(w, callee, callee.root, calleeEnv, ['root'], at, owner);
      w.stack.pop();
    }
  }
  const kids = node.children ?? [];
  for (let k = 0; k < kids.length; k++) walkNode(w, tree, kids[k], env, [...path, 'children', k], report, owner);
}

/**
 * The scene references of a validated tree with its arguments, as diagnostics (empty when
 * all resolve). Literal ids are reported at their argument's path; a parameter value at
 * `['args', name]` (given) or `['params', name, 'default']`; anything inside a called
 * subtree at the path of the outermost subtree call, the message naming the callee node.
 */
export function checkTreeReferences(tree: BehaviorTreeDef, opts: ReferenceCheckOptions): Diagnostic[] {
  const w: Walk = { opts, out: [], stack: [tree.id] };
  const env = bindEnv(w, tree, opts.args ?? {}, (k, given) => (given ? ['args', k] : ['params', k, 'default']), `tree ${q(tree.id)}`);
  walkNode(w, tree, tree.root, env, ['root'], null, opts.owner);
  return w.out;
}
