/**
 * What a tree node shows on the canvas: a title (its id, else its type), its type and
 * category, and one row per key port: every argument it has, in the order its type declares
 * them, plus each required argument it lacks (marked missing). Values are short text: a
 * point as `(x, y, z)`, a `$name` marked as a parameter reference, anything long cut.
 */
import { paramRef, type ArgJson, type NodeCategory, type NodeTypeRegistry, type PortType, type TreeNodeDef } from '../../behavior/tree/index.ts';

/** One port row of a node. */
export interface PortRow {
  readonly port: string;
  /** The port's declared type; undefined for an argument the type does not declare. */
  readonly type?: PortType;
  /** The value as short text ('' when missing). */
  readonly text: string;
  /** The value is a `$name` reference to a tree parameter. */
  readonly isParam: boolean;
  /** A required argument the node lacks. */
  readonly isMissing: boolean;
}

/** The label of a node. */
export interface NodeSummary {
  readonly title: string;
  readonly type: string;
  /** 'unknown' for a type the registry lacks. */
  readonly category: NodeCategory | 'unknown';
  readonly capability?: string;
  readonly rows: PortRow[];
}

/** The longest value text a row shows. */
export const MAX_VALUE_CHARS = 40;

function cut(s: string): string {
  return s.length > MAX_VALUE_CHARS ? `${s.slice(0, MAX_VALUE_CHARS - 1)}…` : s;
}

/** A value as short text. */
export function formatArg(value: ArgJson): string {
  if (typeof value === 'string') return cut(value);
  if (typeof value === 'number') return String(Math.round(value * 1000) / 1000);
  if (Array.isArray(value) && value.length === 3 && value.every((x) => typeof x === 'number')) {
    return cut(`(${value.map((x) => formatArg(x)).join(', ')})`);
  }
  return cut(JSON.stringify(value));
}

/** The summary of one node against the registry. */
export function summarizeNode(node: TreeNodeDef, registry: NodeTypeRegistry): NodeSummary {
  const spec = registry[node.type];
  const args = node.args ?? {};
  const rows: PortRow[] = [];
  const declared = spec === undefined ? [] : Object.keys(spec.ports);
  for (const port of declared) {
    const p = spec.ports[port];
    const v = args[port];
    if (v === undefined) {
      if (p.required === true) rows.push({ port, type: p.type, text: '', isParam: false, isMissing: true });
      continue;
    }
    rows.push({ port, type: p.type, text: formatArg(v), isParam: paramRef(v) !== null, isMissing: false });
  }
  for (const port of Object.keys(args)) {
    if (declared.includes(port)) continue;
    rows.push({ port, text: formatArg(args[port]), isParam: paramRef(args[port]) !== null, isMissing: false });
  }
  return {
    title: node.id ?? (spec?.isSubtree === true && typeof args.tree === 'string' ? `→ ${args.tree}` : node.type),
    type: node.type,
    category: spec?.category ?? 'unknown',
    ...(spec?.capability !== undefined ? { capability: spec.capability } : {}),
    rows,
  };
}
