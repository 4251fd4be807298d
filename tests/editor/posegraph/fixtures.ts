/**
 * Fixtures for the pose graph editor tests: the shipped default character type's graph, the
 * standard registry (without Rapier: the physical reaction is its pass-through stand-in,
 * same type name and kind), the reference humanoid, and a small graph builder.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createStandardRegistry } from '../../../src/choreographers/standard-registry.ts';
import type { PoseGraphDef, PoseGraphEdge, PoseGraphNode } from '../../../src/core/posegraph/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';

const DEFAULT_TYPE = fileURLToPath(new URL('../../../public/assets/character-types/default.json', import.meta.url));

/** The text of public/assets/character-types/default.json. */
export const defaultTypeText = readFileSync(DEFAULT_TYPE, 'utf8');

/** A fresh copy of the default character type's pose graph. */
export function defaultGraph(): PoseGraphDef {
  return (JSON.parse(defaultTypeText) as { posegraph: PoseGraphDef }).posegraph;
}

/** The standard registry, shared by the tests (registries are passed in). */
export const registry = createStandardRegistry();

/** The reference humanoid (32 joints). */
export const skeleton = createReferenceHumanoid();

/**
 * A graph from a compact description: nodes as `id:kind` where kind is a choreographer type
 * name, `blend`, `output`, `filter=<type>` or `probe=<type>`; edges as `from>to` with an
 * optional `[weight]`.
 */
export function makeGraph(nodes: readonly string[], edges: readonly string[], extra: Partial<PoseGraphDef> = {}): PoseGraphDef {
  const nodeList = nodes.map((spec): PoseGraphNode => {
    const [id, kind] = spec.split(':');
    if (kind === 'blend') return { id, type: 'blend' };
    if (kind === 'output') return { id, type: 'output' };
    if (kind.startsWith('filter=')) return { id, type: 'filter', filter: kind.slice(7) };
    if (kind.startsWith('probe=')) return { id, type: 'probe', probe: kind.slice(6) };
    return { id, type: 'choreographer', choreographer: kind };
  });
  const edgeList = edges.map((spec): PoseGraphEdge => {
    const m = /^([^>]+)>([^[]+)(?:\[(.*)\])?$/.exec(spec);
    if (m === null) throw new Error(`bad edge spec ${spec}`);
    return m[3] === undefined ? { from: m[1], to: m[2] } : { from: m[1], to: m[2], weight: m[3] };
  });
  return { kind: 'posegraph', schemaVersion: 1, params: {}, nodes: nodeList, edges: edgeList, ...extra };
}
