/**
 * Instantiation: a validated tree def plus argument values become a flat list of instance
 * nodes (depth first, the root at 0), each with its spec, its path string ('root/0/1') and
 * its arguments with every `$name` resolved. A subtree call gets the callee's root as its one
 * child, instantiated with the call's bound arguments over the callee's defaults. Definition
 * and runtime state never mix: the def is only read.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { checkLiteral, paramRef } from './ports.ts';
import type { NodeTypeRegistry, NodeTypeSpec } from './registry.ts';
import type { ArgJson, BehaviorTreeDef, TreeNodeDef } from './schema.ts';
import type { ArgValue, ResolvedArgs } from './task-runner.ts';
import { paramPort, type TreeLibrary } from './validate.ts';

/** Nested subtree calls deeper than this are a programmer error (validation refuses cycles). */
export const MAX_SUBTREE_DEPTH = 64;

/** One node of an instantiated tree. */
export interface InstanceNode {
  readonly spec: NodeTypeSpec;
  /** 'root', 'root/0', 'root/0/1', ...; a subtree call's callee root is '<call>/0'. */
  readonly path: string;
  readonly args: ResolvedArgs;
  readonly children: readonly number[];
}

/** Parameter values by name. */
export type TreeArgs = { readonly [param: string]: ArgValue };

/** The result of instantiation. */
export type Instantiation =
  | { readonly ok: true; readonly nodes: InstanceNode[] }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

/** Checks argument values against a tree's parameters; fills in defaults. */
export function bindTreeArgs(tree: BehaviorTreeDef, args: TreeArgs): { env: TreeArgs; diagnostics: Diagnostic[] } {
  const env: { [k: string]: ArgValue } = {};
  const diagnostics: Diagnostic[] = [];
  for (const k of Object.keys(args)) {
    if (tree.params[k] === undefined) {
      diagnostics.push(diagnostic('behavior/bad-argument', ['args', k], `tree ${JSON.stringify(tree.id)} has no parameter ${JSON.stringify(k)}`));
    }
  }
  for (const k of Object.keys(tree.params)) {
    const param = tree.params[k];
    const value = args[k] ?? (param.default as ArgValue | undefined);
    if (value === undefined) {
      diagnostics.push(diagnostic('behavior/bad-argument', ['args', k], `tree ${JSON.stringify(tree.id)} needs a value for ${JSON.stringify(k)}`));
      continue;
    }
    const why = checkLiteral(value as ArgJson, paramPort(param));
    if (why !== null) diagnostics.push(diagnostic('behavior/bad-argument', ['args', k], `parameter ${JSON.stringify(k)} ${why}`));
    env[k] = value;
  }
  return { env, diagnostics };
}

/** Replaces `$name` strings (at any depth) by their values in `env`. */
export function resolveArg(value: ArgJson, env: TreeArgs): ArgValue {
  const ref = paramRef(value);
  if (ref !== null) return env[ref] ?? null;
  if (Array.isArray(value)) return value.map((v) => resolveArg(v, env));
  if (value !== null && typeof value === 'object') {
    const out: { [k: string]: ArgValue } = {};
    for (const k of Object.keys(value)) out[k] = resolveArg(value[k], env);
    return out;
  }
  return value;
}

interface Build {
  readonly registry: NodeTypeRegistry;
  readonly library: TreeLibrary;
  readonly nodes: InstanceNode[];
}

function build(b: Build, def: TreeNodeDef, env: TreeArgs, path: string, depth: number): number {
  const spec = b.registry[def.type];
  if (spec === undefined) throw new Error(`[behavior] node type ${JSON.stringify(def.type)} is not in the registry; validate first`);
  const index = b.nodes.length;
  const raw = def.args ?? {};
  const args: { [k: string]: ArgValue } = {};
  for (const k of Object.keys(raw)) args[k] = resolveArg(raw[k], env);
  const children: number[] = [];
  b.nodes.push({ spec, path, args, children });
  if (spec.isSubtree === true) {
    if (depth >= MAX_SUBTREE_DEPTH) throw new Error(`[behavior] subtree calls nest deeper than ${MAX_SUBTREE_DEPTH} at ${path}; validate first`);
    const callee = b.library[args.tree as string];
    if (callee === undefined) throw new Error(`[behavior] unknown subtree ${JSON.stringify(args.tree)} at ${path}; validate first`);
    const bound = args.args !== undefined && args.args !== null && typeof args.args === 'object' && !Array.isArray(args.args)
      ? args.args : {};
    const calleeEnv: { [k: string]: ArgValue } = {};
    for (const k of Object.keys(callee.params)) {
      const v = bound[k] ?? (callee.params[k].default as ArgValue | undefined);
      if (v !== undefined) calleeEnv[k] = v;
    }
    children.push(build(b, callee.root, calleeEnv, `${path}/0`, depth + 1));
    return index;
  }
  const kids = def.children ?? [];
  for (let k = 0; k < kids.length; k++) children.push(build(b, kids[k], env, `${path}/${k}`, depth));
  return index;
}

/**
 * Instantiates `tree` (validated) with `args` for its parameters. Argument values that are
 * missing, unknown or of the wrong type come back as `behavior/bad-argument` diagnostics at
 * `['args', name]`. `library` supplies the callees of subtree calls (the tree itself is
 * added to it).
 */
export function instantiateTree(tree: BehaviorTreeDef, args: TreeArgs, registry: NodeTypeRegistry, library: TreeLibrary = {}): Instantiation {
  const { env, diagnostics } = bindTreeArgs(tree, args);
  if (diagnostics.length > 0) return { ok: false, diagnostics };
  const b: Build = { registry, library: { ...library, [tree.id]: tree }, nodes: [] };
  build(b, tree.root, env, 'root', 0);
  return { ok: true, nodes: b.nodes };
}
