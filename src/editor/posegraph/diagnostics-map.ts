/**
 * Which node or edge each diagnostic concerns, so that the editor shows it there (a red
 * border and a tooltip). Validation paths start `["nodes", i, ...]` or `["edges", i, ...]`;
 * anything else (no output, a parameter) concerns the graph as a whole.
 */
import type { Diagnostic, Severity } from '../../core/diagnostics/index.ts';

/** Diagnostics sorted by what they concern; indices into the graph's `nodes` and `edges`. */
export interface DiagnosticTargets {
  readonly byNode: ReadonlyMap<number, readonly Diagnostic[]>;
  readonly byEdge: ReadonlyMap<number, readonly Diagnostic[]>;
  readonly graphLevel: readonly Diagnostic[];
}

const RANK: Record<Severity, number> = { info: 0, warning: 1, error: 2 };

function push(map: Map<number, Diagnostic[]>, key: number, d: Diagnostic): void {
  const list = map.get(key);
  if (list === undefined) map.set(key, [d]);
  else list.push(d);
}

/** Sorts graph-relative diagnostics onto nodes, edges and the graph (counts bound the indices). */
export function mapDiagnostics(nNodes: number, nEdges: number, diagnostics: readonly Diagnostic[]): DiagnosticTargets {
  const byNode = new Map<number, Diagnostic[]>();
  const byEdge = new Map<number, Diagnostic[]>();
  const graphLevel: Diagnostic[] = [];
  for (const d of diagnostics) {
    const [list, index] = d.path;
    if (list === 'nodes' && typeof index === 'number' && index >= 0 && index < nNodes) push(byNode, index, d);
    else if (list === 'edges' && typeof index === 'number' && index >= 0 && index < nEdges) push(byEdge, index, d);
    else graphLevel.push(d);
  }
  return { byNode, byEdge, graphLevel };
}

/** The worst severity among `diagnostics`, or null when there are none. */
export function worstSeverity(diagnostics: readonly Diagnostic[]): Severity | null {
  let worst: Severity | null = null;
  for (const d of diagnostics) if (worst === null || RANK[d.severity] > RANK[worst]) worst = d.severity;
  return worst;
}

/**
 * The diagnostics under `prefix` (e.g. `["characterTypes", 0, "posegraph"]` in a scene's
 * diagnostics) with the prefix taken off their paths, for a host that validates the whole
 * document and hands the editor one graph's share.
 */
export function graphRelativeDiagnostics(diagnostics: readonly Diagnostic[], prefix: readonly (string | number)[]): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const d of diagnostics) {
    if (d.path.length < prefix.length) continue;
    if (prefix.every((p, i) => d.path[i] === p)) out.push({ ...d, path: d.path.slice(prefix.length) });
  }
  return out;
}
