/**
 * The inspector of a pose graph node: its kind, and for a choreographer, filter or probe its
 * params edited against the schema its type registers (a generic form, schema-fields.ts).
 * An edit is one transaction of the document under the graph's path.
 */
import { useMemo } from 'react';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { PoseGraphDef, PoseGraphNode } from '../../core/posegraph/index.ts';
import type { z } from '../../core/zod.ts';
import { nodeParamsTransaction } from '../posegraph/index.ts';
import { indexById, posegraphTransaction } from './doc-edits.ts';
import { SchemaForm } from './schema-form.tsx';
import { schemaFields } from './schema-fields.ts';
import { useApp, useDoc } from './session-context.ts';

/** The registered type of a node, with its params schema, if it has one. */
function nodeTypeOf(node: PoseGraphNode, registry: PoseNodeRegistry): { name: string; schema: z.ZodType } | undefined {
  if (node.type === 'choreographer') {
    const t = registry.choreographers.get(node.choreographer);
    return t === undefined ? undefined : { name: node.choreographer, schema: t.paramsSchema };
  }
  if (node.type === 'filter') {
    const t = registry.filters.get(node.filter);
    return t === undefined ? undefined : { name: node.filter, schema: t.paramsSchema };
  }
  if (node.type === 'probe') {
    const t = registry.probes.get(node.probe);
    return t === undefined ? undefined : { name: node.probe, schema: t.paramsSchema };
  }
  return undefined;
}

/** The pose graph node inspector. */
export function NodeInspector({ characterType, id }: { readonly characterType: string; readonly id: string }) {
  const { session } = useApp();
  const registry = session.env.validation.registry;
  const doc = useDoc((s) => s.doc);
  const typeIndex = indexById(doc.characterTypes, characterType);
  const graph = doc.characterTypes[typeIndex]?.posegraph as PoseGraphDef | undefined;
  const node = graph?.nodes.find((n) => n.id === id);
  const type = node === undefined ? undefined : nodeTypeOf(node, registry);
  const schema = type?.schema;
  const fields = useMemo(() => (schema === undefined ? null : schemaFields(schema)), [schema]);
  if (graph === undefined || node === undefined) return null;
  const params = 'params' in node ? node.params : undefined;
  return (
    <div className="ed-inspector-body" data-testid="insp-node">
      <h3>{node.id}<small>{node.type}{type !== undefined ? ` · ${type.name}` : ''} in {characterType}</small></h3>
      {type === undefined && (node.type === 'blend' || node.type === 'output'
        ? <p className="ed-note">A {node.type} node has no params; its inputs' weights are on the edges.</p>
        : <p className="ed-note">This node's type is not registered, so its params cannot be checked.</p>)}
      {type !== undefined && fields === null && <p className="ed-note">The params of {type.name} have no form; edit the scene JSON.</p>}
      {fields !== null && (
        <SchemaForm fields={fields} params={params} testId="insp-node-param"
          onChange={(next) => {
            const g = session.store.getState().doc.characterTypes[typeIndex]?.posegraph as PoseGraphDef | undefined;
            if (g === undefined) return;
            const r = nodeParamsTransaction(g, id, next);
            if (r.ok) session.apply(posegraphTransaction(typeIndex, r.transaction.changes, r.transaction.label));
          }} />
      )}
    </div>
  );
}
