/**
 * The one catalogue of user-facing diagnostic codes (STYLE.md rule 6). Every Diagnostic a
 * user sees carries a code from here; tests trigger each one. Add codes, never reuse them.
 */

/** How bad a diagnostic is: an error refuses the document, a warning does not. */
export type Severity = 'error' | 'warning' | 'info';

/** Catalogue entries: code -> severity and a one-line title. */
export const DIAGNOSTIC_CATALOGUE = {
  // pose dataflow graph (src/core/posegraph)
  'posegraph/schema': { severity: 'error', title: 'The document does not match the pose graph schema' },
  'posegraph/duplicate-node': { severity: 'error', title: 'Two nodes share an id' },
  'posegraph/unknown-node': { severity: 'error', title: 'An edge names a node that does not exist' },
  'posegraph/cycle': { severity: 'error', title: 'The graph has a cycle' },
  'posegraph/transformer-inputs': { severity: 'error', title: 'A transformer needs exactly one input' },
  'posegraph/generator-input': { severity: 'error', title: 'A generator takes no input' },
  'posegraph/missing-output': { severity: 'error', title: 'The graph has no output node' },
  'posegraph/second-output': { severity: 'error', title: 'The graph has more than one output node' },
  'posegraph/output-inputs': { severity: 'error', title: 'The output needs exactly one input' },
  'posegraph/output-edge': { severity: 'error', title: 'The output node cannot feed another node' },
  'posegraph/unknown-choreographer': { severity: 'error', title: 'Unknown choreographer type' },
  'posegraph/choreographer-params': { severity: 'error', title: 'Choreographer parameters do not match its schema' },
  'posegraph/unknown-param': { severity: 'error', title: 'A weight expression names an unknown parameter' },
  'posegraph/weight-syntax': { severity: 'error', title: 'A weight expression cannot be parsed' },
  'posegraph/unreachable': { severity: 'error', title: 'A node cannot reach the output' },
  'posegraph/blend-inputs': { severity: 'error', title: 'A blend needs at least one input' },
  'posegraph/duplicate-input-index': { severity: 'error', title: 'Two edges into a blend share an input index' },
  'posegraph/single-input': { severity: 'error', title: 'A filter or probe needs exactly one input' },
  'posegraph/unknown-filter': { severity: 'error', title: 'Unknown filter or probe type' },
  'posegraph/node-params': { severity: 'error', title: 'Filter or probe parameters do not match its schema' },
  'posegraph/unknown-joint': { severity: 'error', title: 'A joint name is not in the skeleton' },
  'posegraph/weight-ignored': { severity: 'warning', title: 'A weight on an edge that does not enter a blend is ignored' },
  'posegraph/additive-ignored': { severity: 'warning', title: 'Only an input of a blend can be additive' },
  // scene document (src/core/scene)
  'scene/schema': { severity: 'error', title: 'The document does not match the scene schema' },
  'scene/duplicate-id': { severity: 'error', title: 'Two characters or character types share an id' },
  'scene/unknown-type': { severity: 'error', title: 'A character names a character type that does not exist' },
} as const satisfies Record<string, { severity: Severity; title: string }>;

/** A code from the catalogue. */
export type DiagnosticCode = keyof typeof DIAGNOSTIC_CATALOGUE;

/** What a user must see: a code, its severity, where it is (a JSON path) and a message. */
export interface Diagnostic {
  readonly code: DiagnosticCode;
  readonly severity: Severity;
  /** JSON path into the document, e.g. ["nodes", 3, "choreographer"] or ["edges", 2]. */
  readonly path: readonly (string | number)[];
  readonly message: string;
}

/** Builds a diagnostic with the catalogue's severity for `code`. */
export function diagnostic(code: DiagnosticCode, path: readonly (string | number)[], message: string): Diagnostic {
  return { code, severity: DIAGNOSTIC_CATALOGUE[code].severity, path, message };
}

/** True when any diagnostic is an error. */
export function hasErrors(diagnostics: readonly Diagnostic[]): boolean {
  return diagnostics.some((d) => d.severity === 'error');
}
