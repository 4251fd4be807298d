/**
 * The handles (ports) each pose graph node shows and what flows through them, after
 * DESIGN.md sections 3 and 4: a generator writes a shadow and its mask (a full pose when
 * its mask is the whole skeleton), a transformer reads a pose and writes its input with its
 * own joints overwritten (a full pose), a blend reads n ordered inputs, a filter or probe
 * reads one pose and passes one on, the output reads the final pose.
 *
 * Handle ids: `out` for the one output; `in` for the one input of a transformer, filter,
 * probe or output; `in0`, `in1`, ... for a blend's inputs in their blend order, plus one
 * free handle after the last so that a new input can be connected.
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { orderBlendInputs, type PoseGraphDef, type PoseGraphNode } from '../../core/posegraph/index.ts';
import { maskCoverage, maskFromList, type SkeletonDef } from '../../core/skeleton/index.ts';

/** What a handle carries: a full pose, a shadow with its mask, or either (a blend input). */
export type PoseFlowKind = 'pose' | 'shadow' | 'any';

/** The part a node plays in the graph. */
export type NodeRole = 'generator' | 'transformer' | 'unknown-choreographer' | 'blend' | 'filter' | 'probe' | 'output';

/** One handle of a node. */
export interface HandleSpec {
  readonly id: string;
  readonly flow: PoseFlowKind;
  /** Shown as the handle's tooltip: what flows through it. */
  readonly title: string;
  /** CSS classes: `pg-handle pg-handle--<flow>`, plus `pg-handle--invalid` where no edge belongs. */
  readonly className: string;
  /** True when an edge is attached. */
  readonly connected: boolean;
}

/** A node's handles and what it writes. */
export interface NodePorts {
  readonly role: NodeRole;
  readonly inputs: readonly HandleSpec[];
  readonly outputs: readonly HandleSpec[];
  /** What its output carries (`pose` for a node without output, for edge styling). */
  readonly outFlow: 'pose' | 'shadow';
}

/** The handle id of blend input `position`. */
export function blendInputHandle(position: number): string {
  return `in${position}`;
}

/** The blend input position a handle id names, or -1 when it names none. */
export function blendInputPosition(handle: string | null | undefined): number {
  const m = /^in(\d+)$/.exec(handle ?? '');
  return m === null ? -1 : Number(m[1]);
}

/** Per edge index: its position among its blend's ordered inputs (edges into non-blends absent). */
export function blendInputPositions(graph: PoseGraphDef): Map<number, number> {
  const blends = new Set(graph.nodes.filter((n) => n.type === 'blend').map((n) => n.id));
  const into = new Map<string, { index: number; input?: number }[]>();
  graph.edges.forEach((e, index) => {
    if (!blends.has(e.to)) return;
    const list = into.get(e.to) ?? [];
    list.push(e.input === undefined ? { index } : { index, input: e.input });
    into.set(e.to, list);
  });
  const out = new Map<number, number>();
  for (const list of into.values()) orderBlendInputs(list).forEach((e, position) => out.set(e.index, position));
  return out;
}

/** The role of `node` given the registry (a choreographer of an unknown type has its own). */
export function nodeRole(node: PoseGraphNode, registry: PoseNodeRegistry): NodeRole {
  if (node.type !== 'choreographer') return node.type;
  const type = registry.choreographers.get(node.choreographer);
  return type === undefined ? 'unknown-choreographer' : type.kind;
}

/**
 * How many joints a choreographer node owns on `skeleton`, and of how many: its `joints`
 * list where it has one, else its type's default joints. Null when that cannot be known
 * (no skeleton, an unknown type, or params its type refuses).
 */
export function nodeCoverage(node: PoseGraphNode, registry: PoseNodeRegistry, skeleton: SkeletonDef | undefined): { owned: number; total: number } | null {
  if (node.type !== 'choreographer' || skeleton === undefined) return null;
  const total = skeleton.parents.length;
  if (node.joints !== undefined) return { owned: maskCoverage(maskFromList(skeleton, node.joints).mask), total };
  const type = registry.choreographers.get(node.choreographer);
  if (type === undefined) return null;
  const parsed = type.paramsSchema.safeParse(node.params ?? {});
  if (!parsed.success) return null;
  return { owned: maskCoverage(type.defaultJoints(skeleton, parsed.data)), total };
}

function handle(id: string, flow: PoseFlowKind, title: string, connected: boolean, invalid = false): HandleSpec {
  const className = `pg-handle pg-handle--${flow}${invalid ? ' pg-handle--invalid' : ''}`;
  return { id, flow, title, className, connected };
}

function generatorOutput(coverage: { owned: number; total: number } | null, connected: boolean): HandleSpec {
  if (coverage !== null && coverage.owned === coverage.total) {
    return handle('out', 'pose', `full pose (all ${coverage.total} joints)`, connected);
  }
  const joints = coverage === null ? '' : ` (${coverage.owned} of ${coverage.total} joints)`;
  return handle('out', 'shadow', `shadow and its mask${joints}`, connected);
}

/** Inputs of a single-input node; an edge count above one still shows the one handle. */
function singleInput(title: string, nIn: number): HandleSpec[] {
  return [handle('in', 'pose', title, nIn > 0)];
}

function blendInputs(nIn: number): HandleSpec[] {
  const out: HandleSpec[] = [];
  for (let k = 0; k < nIn; k++) out.push(handle(blendInputHandle(k), 'any', `input ${k}: a pose or a shadow and its mask, weighted`, true));
  out.push(handle(blendInputHandle(nIn), 'any', `input ${nIn} (free): connect to add an input`, false));
  return out;
}

/**
 * The handles of `node`, given how many edges enter it (`nIn`) and leave it (`nOut`). A node
 * that should have no input (a generator) or no output (the output) still gets one, marked
 * invalid, while an edge is attached there, so the edge stays visible with its diagnostic.
 */
export function nodePorts(
  node: PoseGraphNode, registry: PoseNodeRegistry, skeleton: SkeletonDef | undefined, nIn: number, nOut: number,
): NodePorts {
  const role = nodeRole(node, registry);
  const out = nOut > 0;
  switch (role) {
    case 'generator': {
      const output = generatorOutput(nodeCoverage(node, registry, skeleton), out);
      const inputs = nIn > 0 ? [handle('in', 'pose', 'input (a generator takes none)', true, true)] : [];
      return { role, inputs, outputs: [output], outFlow: output.flow === 'shadow' ? 'shadow' : 'pose' };
    }
    case 'transformer':
    case 'unknown-choreographer':
      return {
        role,
        inputs: singleInput('pose in: copied into its shadow before it runs', nIn),
        outputs: [handle('out', 'pose', 'full pose: its input with its own joints overwritten', out)],
        outFlow: 'pose',
      };
    case 'blend':
      return { role, inputs: blendInputs(nIn), outputs: [handle('out', 'pose', 'full pose: the weighted blend', out)], outFlow: 'pose' };
    case 'filter':
      return { role, inputs: singleInput('pose in', nIn), outputs: [handle('out', 'pose', 'full pose: filtered', out)], outFlow: 'pose' };
    case 'probe':
      return { role, inputs: singleInput('pose in: read by the probe', nIn), outputs: [handle('out', 'pose', 'full pose: passed through', out)], outFlow: 'pose' };
    case 'output': {
      const outputs = out ? [handle('out', 'pose', 'output (the output feeds nothing)', true, true)] : [];
      return { role, inputs: singleInput('final pose for the display model', nIn), outputs, outFlow: 'pose' };
    }
  }
}
