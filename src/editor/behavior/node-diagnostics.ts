/**
 * Puts diagnostics on what they concern. Tree diagnostics have paths relative to the tree
 * document (`['root', 'children', 2, 'args', 'duration']`): each goes to the node its path
 * runs through, with the argument it names; the rest (`['params', 'turns', 'default']`,
 * `['id']`, `[]`) belong to the tree as a whole and show on its header. Scene-level
 * diagnostics can be cut down to one document's with `diagnosticsUnder`.
 */
import type { Diagnostic, DiagnosticCode, Severity } from '../../core/diagnostics/index.ts';
import { nodeKey, parentKey, splitDocPath, type DocPath } from './tree-paths.ts';

/** A diagnostic as a node shows it (JSON only). */
export interface NodeDiagnostic {
  readonly code: DiagnosticCode;
  readonly severity: Severity;
  readonly message: string;
  /** The argument it is about, when its path names one. */
  readonly port?: string;
  /** The rest of the path below the node (`['args', 'duration']`, `['children']`, ...). */
  readonly field: readonly (string | number)[];
}

/** Diagnostics by node key, and those about the document as a whole. */
export interface PlacedDiagnostics {
  readonly byNode: { [key: string]: NodeDiagnostic[] };
  readonly document: NodeDiagnostic[];
}

function toNodeDiagnostic(d: Diagnostic, rest: readonly (string | number)[]): NodeDiagnostic {
  const port = rest[0] === 'args' && typeof rest[1] === 'string' ? rest[1] : undefined;
  return { code: d.code, severity: d.severity, message: d.message, field: rest, ...(port !== undefined ? { port } : {}) };
}

/**
 * Places tree diagnostics. `hasNode(key)` says which node keys exist; a path to a node that
 * does not (a stale path) goes to its nearest existing ancestor.
 */
export function placeTreeDiagnostics(diagnostics: readonly Diagnostic[], hasNode: (key: string) => boolean): PlacedDiagnostics {
  const byNode: { [key: string]: NodeDiagnostic[] } = {};
  const document: NodeDiagnostic[] = [];
  for (const d of diagnostics) {
    const split = splitDocPath(d.path);
    if (split === null) {
      document.push(toNodeDiagnostic(d, d.path));
      continue;
    }
    let key: string | null = nodeKey(split.node);
    let rest = split.rest;
    while (key !== null && !hasNode(key)) {
      key = parentKey(key);
      rest = [];
    }
    if (key === null) {
      document.push(toNodeDiagnostic(d, d.path));
      continue;
    }
    (byNode[key] ??= []).push(toNodeDiagnostic(d, rest));
  }
  return { byNode, document };
}

/** The diagnostics whose paths start with `prefix`, with the prefix cut off (e.g. `['trees', 3]`). */
export function diagnosticsUnder(diagnostics: readonly Diagnostic[], prefix: DocPath): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const d of diagnostics) {
    if (d.path.length < prefix.length) continue;
    let match = true;
    for (let i = 0; i < prefix.length && match; i++) match = d.path[i] === prefix[i];
    if (match) out.push({ ...d, path: d.path.slice(prefix.length) });
  }
  return out;
}

/** The worst severity of a list, or null when it is empty. */
export function worstSeverity(list: readonly { readonly severity: Severity }[]): Severity | null {
  let worst: Severity | null = null;
  for (const d of list) {
    if (d.severity === 'error') return 'error';
    if (d.severity === 'warning') worst = 'warning';
    else if (worst === null) worst = 'info';
  }
  return worst;
}
