/**
 * The roles of an event: its tree's actor parameters, each with how it gets its actor
 * (an explicit binding, a query binding, an id among the event's args, the tree's default,
 * or nothing yet: a trigger may still bind it), and the event's other argument values
 * against the tree's other parameters. What the event header node shows, one row each.
 */
import { paramRef, type ArgJson } from '../../behavior/tree/index.ts';
import { formatArg } from './node-summary.ts';
import { treeParams, type EventDocument, type TreeDocument } from './tree-document.ts';

/** How a role gets its actor. */
export type RoleSource = 'binding' | 'query' | 'arg' | 'default' | 'unbound';

/** One role row. */
export interface RoleRow {
  readonly param: string;
  readonly source: RoleSource;
  /** Short text: the actor id, or the query ("nearest idle tagged chaser near (0, 0, 0), 1st"). */
  readonly text: string;
  /** The explicit actor, for the role's actor field (binding or arg). */
  readonly actor?: string;
}

/** One argument row: a non-actor parameter of the tree and the value the event gives it. */
export interface ArgRow {
  readonly param: string;
  readonly type: string;
  /** The event's value as short text, or the tree's default in brackets, or '' when neither. */
  readonly text: string;
  /** Whether the event gives the value (not the default). */
  readonly isGiven: boolean;
  /** A required value that neither the event nor the tree's default gives. */
  readonly isMissing: boolean;
  /** The event gives a value for a name the tree does not declare. */
  readonly isUnknown: boolean;
}

const ORDINAL = ['1st', '2nd', '3rd'];

function nth(k: number): string {
  return ORDINAL[k] ?? `${k + 1}th`;
}

/** The role rows of an event over its tree (in the tree's parameter order). */
export function eventRoles(event: EventDocument, tree: TreeDocument | undefined): RoleRow[] {
  if (tree === undefined) return [];
  const params = treeParams(tree);
  const args = (event.args ?? {}) as { [k: string]: unknown };
  const bindings = event.bindings ?? [];
  const out: RoleRow[] = [];
  for (const [param, def] of Object.entries(params)) {
    if (def.type !== 'actor') continue;
    const explicit = bindings.find((b) => 'param' in b && b.param === param);
    if (explicit !== undefined && 'actor' in explicit) {
      out.push({ param, source: 'binding', text: explicit.actor, actor: explicit.actor });
      continue;
    }
    const query = bindings.find((b) => 'params' in b && b.params.includes(param));
    if (query !== undefined && 'params' in query) {
      const idle = query.idleOnly === false ? '' : 'idle ';
      const tag = query.tag !== undefined ? `tagged ${query.tag} ` : '';
      const near = typeof query.near === 'string' ? query.near : formatArg(query.near as ArgJson);
      const k = query.params.indexOf(param);
      out.push({ param, source: 'query', text: `${nth(k)} nearest ${idle}${tag}near ${near}`.replace(/\s+/g, ' ') });
      continue;
    }
    const given = args[param];
    if (typeof given === 'string' && paramRef(given) === null) {
      out.push({ param, source: 'arg', text: given, actor: given });
      continue;
    }
    if (def.default !== undefined) out.push({ param, source: 'default', text: def.default });
    else out.push({ param, source: 'unbound', text: 'unbound (a trigger may bind it)' });
  }
  return out;
}

/** The argument rows: the tree's non-actor parameters, then args the tree does not declare. */
export function eventArgRows(event: EventDocument, tree: TreeDocument | undefined): ArgRow[] {
  const params = tree === undefined ? {} : treeParams(tree);
  const args = (event.args ?? {}) as { [k: string]: ArgJson };
  const out: ArgRow[] = [];
  for (const [param, def] of Object.entries(params)) {
    if (def.type === 'actor') continue;
    const given = Object.hasOwn(args, param);
    const fallback = def.default !== undefined ? `[${formatArg(def.default as ArgJson)}]` : '';
    out.push({
      param, type: def.type, text: given ? formatArg(args[param]) : fallback,
      isGiven: given, isMissing: !given && def.default === undefined, isUnknown: false,
    });
  }
  for (const k of Object.keys(args)) {
    if (tree !== undefined && Object.hasOwn(params, k)) continue;
    out.push({ param: k, type: '?', text: formatArg(args[k]), isGiven: true, isMissing: false, isUnknown: tree !== undefined });
  }
  return out;
}
