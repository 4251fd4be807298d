/**
 * Checks a character type's capability bindings against its pose graph: every message goes
 * to a choreographer node of the graph and is one its type accepts, every parameter exists,
 * every "$arg" is declared, every status reaction and report names a choreographer.
 */
import type { PoseNodeRegistry } from '../coordinator/index.ts';
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import type { PoseGraphDef } from '../posegraph/index.ts';
import type { CapabilityBindings, CapabilityStep } from './capability-schema.ts';

/** "$name" strings anywhere in a value. */
function argRefs(value: unknown, out: string[]): string[] {
  if (typeof value === 'string' && value.startsWith('$')) out.push(value.slice(1));
  else if (Array.isArray(value)) for (const v of value) argRefs(v, out);
  else if (value !== null && typeof value === 'object') for (const v of Object.values(value)) argRefs(v, out);
  return out;
}

/** Diagnostics for bindings over `graph` (empty when all is well). Never throws. */
export function validateCapabilities(bindings: CapabilityBindings, graph: PoseGraphDef, registry: PoseNodeRegistry): Diagnostic[] {
  const out: Diagnostic[] = [];
  const chorType = new Map<string, string>();
  for (const n of graph.nodes) if (n.type === 'choreographer') chorType.set(n.id, n.choreographer);
  const params = new Set(Object.keys(graph.params ?? {}));
  const checkNode = (node: string, path: (string | number)[]): void => {
    if (!chorType.has(node)) out.push(diagnostic('capability/unknown-node', path, `no choreographer node "${node}" in the pose graph`));
  };
  const checkSteps = (name: string, steps: readonly CapabilityStep[], path: (string | number)[], args: Record<string, string>): void => {
    steps.forEach((step, i) => {
      const p = [...path, i];
      if ('send' in step) {
        checkNode(step.send.to, [...p, 'send', 'to']);
        const type = registry.choreographers.get(chorType.get(step.send.to) ?? '');
        if (type?.messages !== undefined && !Object.hasOwn(type.messages, step.send.type)) {
          out.push(diagnostic('capability/unknown-message', [...p, 'send', 'type'], `${type.type} does not accept "${step.send.type}"; it accepts ${Object.keys(type.messages).join(', ')}`));
        }
        for (const ref of argRefs(step.send.data ?? {}, [])) {
          if (!Object.hasOwn(args, ref)) out.push(diagnostic('capability/unknown-arg', [...p, 'send', 'data'], `"${name}" has no argument "${ref}"`));
        }
      } else {
        const param = 'raise' in step ? step.raise : 'lower' in step ? step.lower : step.set;
        if (!params.has(param)) out.push(diagnostic('capability/unknown-param', p, `the pose graph has no parameter "${param}"`));
      }
    });
  };
  for (const [name, b] of Object.entries(bindings)) {
    const base = ['capabilities', name];
    checkSteps(name, b.start, [...base, 'start'], b.args);
    checkSteps(name, b.stop, [...base, 'stop'], b.args);
    b.on.forEach((r, i) => {
      if ('status' in r) checkNode(r.status.node, [...base, 'on', i, 'status', 'node']);
      checkSteps(name, r.do, [...base, 'on', i, 'do'], b.args);
    });
    if (b.report !== undefined) checkNode(b.report, [...base, 'report']);
  }
  return out;
}
