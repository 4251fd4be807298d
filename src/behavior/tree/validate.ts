/**
 * Validation of a behavior tree document: the schema first, then every node against the
 * node registry, as named steps that append catalogue diagnostics; never throws for a value
 * JSON can express. Paths name the node and, where one argument is at fault, the argument:
 * `['root', 'children', 2, 'args', 'duration']`.
 *
 * Checks: unknown node type (`behavior/unknown-node`), a leaf with children or a decorator
 * without exactly one child (`behavior/leaf-children`), a missing, unknown or mistyped
 * argument (`behavior/bad-argument`), a `$name` the tree does not declare
 * (`behavior/unbound-param`), a subtree call to a tree the library lacks
 * (`behavior/unknown-subtree`) and a subtree call that leads back into a cycle
 * (`behavior/recursive-subtree`).
 */
import { diagnostic, hasErrors, type Diagnostic } from '../../core/diagnostics/index.ts';
import { checkLiteral, paramFitsPort, paramRef, type PortSpec } from './ports.ts';
import type { NodeTypeRegistry, NodeTypeSpec } from './registry.ts';
import { BehaviorTreeSchema, type ArgJson, type BehaviorTreeDef, type TreeNodeDef, type TreeParamDef } from './schema.ts';
import type { ConditionRegistry } from './task-runner.ts';

/** Trees by id, for subtree calls. */
export type TreeLibrary = { readonly [id: string]: BehaviorTreeDef };

/** What validation checks against. */
export interface ValidateTreeOptions {
  readonly registry: NodeTypeRegistry;
  /** The trees subtree calls may name (the tree itself need not be in it). Default none. */
  readonly library?: TreeLibrary;
  /** When given, a condition name it lacks is `behavior/bad-argument`. */
  readonly conditions?: ConditionRegistry;
}

/** The result: the parsed tree when nothing is an error, else diagnostics. */
export type TreeValidation =
  | { readonly ok: true; readonly tree: BehaviorTreeDef; readonly diagnostics: Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

type Path = (string | number)[];

interface Ctx {
  readonly tree: BehaviorTreeDef;
  readonly opts: ValidateTreeOptions;
  readonly library: TreeLibrary;
  readonly out: Diagnostic[];
}

const q = (s: string): string => JSON.stringify(s.length > 64 ? `${s.slice(0, 61)}...` : s);

function nodeName(node: TreeNodeDef): string {
  return node.id !== undefined ? `${node.type} ${q(node.id)}` : node.type;
}

/** Checks one argument value (a literal or a `$name`) against a port of the node. */
function checkValue(ctx: Ctx, node: TreeNodeDef, path: Path, name: string, value: ArgJson, port: PortSpec): void {
  const ref = paramRef(value);
  if (ref !== null) {
    const param = ctx.tree.params[ref];
    if (param === undefined) {
      ctx.out.push(diagnostic('behavior/unbound-param', path,
        `${nodeName(node)}: ${q(String(value))} names no parameter of tree ${q(ctx.tree.id)}`));
    } else if (!paramFitsPort(param.type, port.type)) {
      ctx.out.push(diagnostic('behavior/bad-argument', path,
        `${nodeName(node)}: argument ${q(name)} needs a ${port.type}, but parameter ${q(ref)} is a ${param.type}`));
    }
    return;
  }
  const why = checkLiteral(value, port);
  if (why !== null) ctx.out.push(diagnostic('behavior/bad-argument', path, `${nodeName(node)}: argument ${q(name)} ${why}`));
}

/** Checks a node's arguments against its ports: missing, unknown and mistyped ones. */
function checkArgs(ctx: Ctx, node: TreeNodeDef, spec: NodeTypeSpec, path: Path): void {
  const args = node.args ?? {};
  for (const name of Object.keys(spec.ports)) {
    if (spec.ports[name].required === true && args[name] === undefined) {
      ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', name],
        `${nodeName(node)} needs argument ${q(name)} (${spec.ports[name].description})`));
    }
  }
  for (const name of Object.keys(args)) {
    const port = spec.ports[name];
    if (port === undefined) {
      ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', name],
        `${nodeName(node)} has no argument ${q(name)}`));
      continue;
    }
    checkValue(ctx, node, [...path, 'args', name], name, args[name], port);
  }
  if (spec.type === 'weightedSelector' || spec.type === 'weightedSequence') checkWeights(ctx, node, path);
  if (spec.type === 'condition') checkCondition(ctx, node, path);
  if (spec.isSubtree === true) checkSubtreeCall(ctx, node, path);
}

function checkWeights(ctx: Ctx, node: TreeNodeDef, path: Path): void {
  const w = node.args?.weights;
  const n = node.children?.length ?? 0;
  if (Array.isArray(w) && w.length !== n) {
    ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', 'weights'],
      `${nodeName(node)} has ${w.length} weights for ${n} children`));
  }
}

/** Condition arguments may use `$name` too; a condition registry, when given, must know the name. */
function checkCondition(ctx: Ctx, node: TreeNodeDef, path: Path): void {
  const name = node.args?.name;
  if (ctx.opts.conditions !== undefined && typeof name === 'string' && paramRef(name) === null
    && ctx.opts.conditions[name] === undefined) {
    ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', 'name'], `${nodeName(node)}: no condition ${q(name)}`));
  }
  checkInnerRefs(ctx, node, path);
}

/** `$name` strings inside a record argument must be bound (their type is the callee's business). */
function checkInnerRefs(ctx: Ctx, node: TreeNodeDef, path: Path): void {
  const inner = node.args?.args;
  if (inner === null || typeof inner !== 'object' || Array.isArray(inner)) return;
  for (const k of Object.keys(inner)) {
    const ref = paramRef(inner[k]);
    if (ref !== null && ctx.tree.params[ref] === undefined) {
      ctx.out.push(diagnostic('behavior/unbound-param', [...path, 'args', 'args', k],
        `${nodeName(node)}: ${q(String(inner[k]))} names no parameter of tree ${q(ctx.tree.id)}`));
    }
  }
}

/** A subtree call: the callee exists and each bound argument fits the callee's parameter. */
function checkSubtreeCall(ctx: Ctx, node: TreeNodeDef, path: Path): void {
  const treeId = node.args?.tree;
  if (typeof treeId !== 'string') return;
  const callee = treeId === ctx.tree.id ? ctx.tree : ctx.library[treeId];
  if (callee === undefined) {
    ctx.out.push(diagnostic('behavior/unknown-subtree', [...path, 'args', 'tree'], `${nodeName(node)} calls unknown tree ${q(treeId)}`));
    return;
  }
  const cycle = cycleFrom(ctx, treeId, [ctx.tree.id]);
  if (cycle !== null) {
    ctx.out.push(diagnostic('behavior/recursive-subtree', [...path, 'args', 'tree'],
      `${nodeName(node)} calls ${q(treeId)}, which leads to a cycle: ${cycle.map(q).join(' -> ')}`));
  }
  const bound = node.args?.args;
  const rec = bound !== null && typeof bound === 'object' && !Array.isArray(bound) ? bound : {};
  for (const k of Object.keys(rec)) {
    const param = callee.params[k];
    if (param === undefined) {
      ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', 'args', k], `tree ${q(treeId)} has no parameter ${q(k)}`));
      continue;
    }
    checkValue(ctx, node, [...path, 'args', 'args', k], k, rec[k], paramPort(param));
  }
  for (const k of Object.keys(callee.params)) {
    if (rec[k] === undefined && callee.params[k].default === undefined) {
      ctx.out.push(diagnostic('behavior/bad-argument', [...path, 'args', 'args', k],
        `${nodeName(node)} binds no value to ${q(k)}, which tree ${q(treeId)} needs`));
    }
  }
}

/** The port a parameter of this type would be. */
export function paramPort(param: TreeParamDef): PortSpec {
  return { type: param.type, required: param.default === undefined, description: param.description ?? param.type };
}

/** The tree ids that `tree`'s subtree calls name, in document order. */
export function subtreeCalls(root: TreeNodeDef, registry: NodeTypeRegistry): string[] {
  const out: string[] = [];
  const stack: TreeNodeDef[] = [root];
  while (stack.length > 0) {
    const node = stack.pop() as TreeNodeDef;
    if (registry[node.type]?.isSubtree === true && typeof node.args?.tree === 'string') out.push(node.args.tree);
    const kids = node.children ?? [];
    for (let k = kids.length - 1; k >= 0; k--) stack.push(kids[k]);
  }
  return out;
}

/**
 * A cycle reachable from tree `id` through subtree calls, as the ids along it (ending where
 * it started), or null. `trail` holds the callers so far; unknown trees end the search.
 */
function cycleFrom(ctx: Ctx, id: string, trail: string[]): string[] | null {
  const at = trail.indexOf(id);
  if (at >= 0) return [...trail.slice(at), id];
  const tree = id === ctx.tree.id ? ctx.tree : ctx.library[id];
  if (tree === undefined) return null;
  const next = [...trail, id];
  for (const callee of subtreeCalls(tree.root, ctx.opts.registry)) {
    const cycle = cycleFrom(ctx, callee, next);
    if (cycle !== null) return cycle;
  }
  return null;
}

/** Walks every node: its type, its child count and its arguments. */
function checkNode(ctx: Ctx, node: TreeNodeDef, path: Path): void {
  const spec = ctx.opts.registry[node.type];
  const kids = node.children ?? [];
  if (spec === undefined) {
    ctx.out.push(diagnostic('behavior/unknown-node', [...path, 'type'], `unknown node type ${q(node.type)}`));
  } else {
    const n = kids.length;
    if (spec.category === 'leaf' && n > 0) {
      ctx.out.push(diagnostic('behavior/leaf-children', [...path, 'children'], `${nodeName(node)} is a leaf but has ${n} children`));
    } else if (spec.category === 'decorator' && n !== 1) {
      ctx.out.push(diagnostic('behavior/leaf-children', path, `${nodeName(node)} is a decorator and needs exactly one child, not ${n}`));
    }
    checkArgs(ctx, node, spec, path);
  }
  for (let k = 0; k < kids.length; k++) checkNode(ctx, kids[k], [...path, 'children', k]);
}

/** Zod issues as `behavior/schema` diagnostics at their paths. */
function schemaDiagnostics(issues: readonly { path: readonly PropertyKey[]; message: string }[]): Diagnostic[] {
  return issues.map((issue) => {
    const path: Path = issue.path.map((k) => (typeof k === 'number' ? k : String(k)));
    return diagnostic('behavior/schema', path, `${path.length > 0 ? path.join('.') : 'document'}: ${issue.message}`);
  });
}

/**
 * Validates a behavior tree document: the schema (each issue a `behavior/schema`
 * diagnostic at its path), then every node against `opts.registry`, subtree calls against
 * `opts.library`. Returns `ok: true` with the parsed tree when no diagnostic is an error.
 */
export function validateBehaviorTree(doc: unknown, opts: ValidateTreeOptions): TreeValidation {
  const parsed = BehaviorTreeSchema.safeParse(doc);
  if (!parsed.success) return { ok: false, diagnostics: schemaDiagnostics(parsed.error.issues) };
  const ctx: Ctx = { tree: parsed.data, opts, library: opts.library ?? {}, out: [] };
  checkNode(ctx, ctx.tree.root, ['root']);
  const diagnostics = ctx.out;
  return hasErrors(diagnostics) ? { ok: false, diagnostics } : { ok: true, tree: ctx.tree, diagnostics };
}

/** The result of validating several trees that call each other. */
export type LibraryValidation =
  | { readonly ok: true; readonly library: TreeLibrary; readonly diagnostics: Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

/**
 * Validates a set of tree documents that may call each other: each is parsed, then each is
 * validated against the others. Diagnostic paths start with the document's index.
 */
export function validateTreeLibrary(docs: readonly unknown[], opts: Omit<ValidateTreeOptions, 'library'>): LibraryValidation {
  const library: { [id: string]: BehaviorTreeDef } = {};
  const diagnostics: Diagnostic[] = [];
  const skip = new Set<number>();
  for (let i = 0; i < docs.length; i++) {
    const parsed = BehaviorTreeSchema.safeParse(docs[i]);
    if (!parsed.success) {
      skip.add(i);
      for (const d of schemaDiagnostics(parsed.error.issues)) diagnostics.push({ ...d, path: [i, ...d.path] });
    } else if (library[parsed.data.id] !== undefined) {
      skip.add(i);
      diagnostics.push(diagnostic('behavior/schema', [i, 'id'], `two trees have the id ${q(parsed.data.id)}`));
    } else {
      library[parsed.data.id] = parsed.data;
    }
  }
  for (let i = 0; i < docs.length; i++) {
    if (skip.has(i)) continue;
    const r = validateBehaviorTree(docs[i], { ...opts, library });
    for (const d of r.diagnostics) diagnostics.push({ ...d, path: [i, ...d.path] });
  }
  return hasErrors(diagnostics) ? { ok: false, diagnostics } : { ok: true, library, diagnostics };
}

/**
 * Parses JSON text and validates it as a behavior tree. Text that is not JSON gives one
 * `behavior/schema` diagnostic at the empty path; nothing throws.
 */
export function parseBehaviorTree(json: string, opts: ValidateTreeOptions): TreeValidation {
  let doc: unknown;
  try {
    doc = JSON.parse(json);
  } catch (err) {
    const reason = err instanceof Error ? err.message : String(err);
    return { ok: false, diagnostics: [diagnostic('behavior/schema', [], `the text is not JSON: ${reason}`)] };
  }
  return validateBehaviorTree(doc, opts);
}

/**
 * The JSON text of a tree (2-space indent), keys in the schema's order when it matches the
 * schema, so the same tree always gives the same text; `parseBehaviorTree` gives it back.
 */
export function serializeBehaviorTree(tree: BehaviorTreeDef): string {
  const canonical = BehaviorTreeSchema.safeParse(tree);
  return JSON.stringify(canonical.success ? canonical.data : tree, null, 2);
}
