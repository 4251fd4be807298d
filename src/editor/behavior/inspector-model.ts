/**
 * What the inspector lists for a selected node: one field per port its type declares (then
 * any argument the type does not know), each with the port's type, whether it is required,
 * the enum values, the current value as text, the tree parameters whose type fits it (to
 * offer `$name`) and the diagnostics about it.
 */
import { paramFitsPort, type ArgJson, type NodeTypeRegistry, type PortType } from '../../behavior/tree/index.ts';
import type { NodeDiagnostic } from './node-diagnostics.ts';
import { portTypeText } from './palette.ts';
import { formatPortInput } from './port-input.ts';
import { treeParams, type TreeDocument } from './tree-document.ts';
import { nodeAt, type NodePath } from './tree-paths.ts';

/** One argument field. */
export interface PortField {
  readonly port: string;
  /** Undefined for an argument the node type does not declare. */
  readonly type?: PortType;
  readonly typeText: string;
  readonly description: string;
  readonly required: boolean;
  readonly values?: readonly string[];
  readonly value: ArgJson | undefined;
  readonly text: string;
  /** `$name` references that fit the port. */
  readonly params: readonly string[];
  readonly diagnostics: readonly NodeDiagnostic[];
}

/** The tree parameters that may feed a port of type `type`, as `$name` strings. */
export function fittingParams(tree: TreeDocument, type: PortType | undefined): string[] {
  return Object.entries(treeParams(tree))
    .filter(([, p]) => type === undefined || paramFitsPort(p.type, type))
    .map(([name]) => `$${name}`);
}

/** The argument fields of the node at `path` (empty when there is none). */
export function portFields(tree: TreeDocument, registry: NodeTypeRegistry, path: NodePath, diagnostics: readonly NodeDiagnostic[] = []): PortField[] {
  const node = nodeAt(tree, path);
  if (node === undefined) return [];
  const spec = registry[node.type];
  const args = node.args ?? {};
  const about = (port: string): NodeDiagnostic[] => diagnostics.filter((d) => d.port === port);
  const out: PortField[] = [];
  for (const [port, p] of Object.entries(spec?.ports ?? {})) {
    out.push({
      port, type: p.type, typeText: portTypeText(p), description: p.description, required: p.required === true,
      ...(p.values !== undefined ? { values: p.values } : {}),
      value: args[port], text: formatPortInput(args[port]), params: fittingParams(tree, p.type), diagnostics: about(port),
    });
  }
  for (const port of Object.keys(args)) {
    if (spec?.ports[port] !== undefined) continue;
    out.push({
      port, typeText: 'unknown argument', description: `${node.type} declares no argument ${JSON.stringify(port)}`, required: false,
      value: args[port], text: formatPortInput(args[port]), params: fittingParams(tree, undefined), diagnostics: about(port),
    });
  }
  return out;
}
