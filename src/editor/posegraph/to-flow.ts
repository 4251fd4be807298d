/**
 * Model -> flow: the React Flow nodes and edges that draw a pose graph. Positions come from
 * the graph's `layout`; nodes without an entry are placed by the automatic layout. Each
 * node's data carries its handles (what flows through them), its solo and mute flags and
 * its diagnostics; each edge's data carries its weight expression for the label. The
 * reverse, for a flow that nobody edited, is `graphFromFlow` (flow-to-graph.ts).
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef, PoseGraphNode } from '../../core/posegraph/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { resolvedPositions } from './auto-layout.ts';
import { mapDiagnostics, worstSeverity } from './diagnostics-map.ts';
import { isMuted, isSolo, layoutEntry } from './editor-layout.ts';
import { edgeFlowIds, nodeFlowIds } from './flow-ids.ts';
import { flowNodeType, type PoseFlowEdge, type PoseFlowNode } from './flow-types.ts';
import { blendInputHandle, blendInputPositions, nodePorts, type NodeRole } from './node-ports.ts';

/** Options for {@link toFlow}. */
export interface ToFlowOptions {
  /** The character's skeleton: tells a generator's full pose from a partial shadow. */
  readonly skeleton?: SkeletonDef;
}

/** A drawn pose graph. */
export interface PoseFlowView {
  readonly nodes: PoseFlowNode[];
  readonly edges: PoseFlowEdge[];
  /** Diagnostics that concern no one node or edge (no output, a parameter, the schema). */
  readonly graphDiagnostics: readonly Diagnostic[];
}

function subtitle(node: PoseGraphNode, role: NodeRole, nIn: number): string {
  switch (node.type) {
    case 'choreographer':
      return `${role === 'unknown-choreographer' ? 'unknown type' : role} · ${node.choreographer}`;
    case 'blend':
      return `blend · ${nIn === 1 ? '1 input' : `${nIn} inputs`}`;
    case 'filter':
      return `filter · ${node.filter}`;
    case 'probe':
      return `probe · ${node.probe}`;
    case 'output':
      return 'output · display model';
  }
}

/** Edge counts per node id: in and out over edges whose other end exists. */
function edgeCounts(graph: PoseGraphDef): { nIn: Map<string, number>; nOut: Map<string, number> } {
  const ids = new Set(graph.nodes.map((n) => n.id));
  const nIn = new Map<string, number>();
  const nOut = new Map<string, number>();
  for (const e of graph.edges) {
    if (!ids.has(e.from) || !ids.has(e.to)) continue;
    nIn.set(e.to, (nIn.get(e.to) ?? 0) + 1);
    nOut.set(e.from, (nOut.get(e.from) ?? 0) + 1);
  }
  return { nIn, nOut };
}

/**
 * Draws `graph`: one flow node per graph node (type `pose-<node type>`, id = its graph id),
 * one flow edge per graph edge (type `weighted`; an edge with an unknown end is kept but
 * hidden). `diagnostics` are graph-relative (paths start at the graph); each lands on the
 * node or edge its path names, the rest come back as `graphDiagnostics`. Pure: the same
 * arguments give equal results.
 */
export function toFlow(
  graph: PoseGraphDef, registry: PoseNodeRegistry, diagnostics: readonly Diagnostic[] = [], options: ToFlowOptions = {},
): PoseFlowView {
  const targets = mapDiagnostics(graph.nodes.length, graph.edges.length, diagnostics);
  const positions = resolvedPositions(graph);
  const { nIn, nOut } = edgeCounts(graph);
  const nodeIds = nodeFlowIds(graph);
  const firstIndex = new Map<string, number>();
  const outFlow = new Map<string, 'pose' | 'shadow'>();
  const nodes: PoseFlowNode[] = graph.nodes.map((node, index) => {
    if (!firstIndex.has(node.id)) firstIndex.set(node.id, index);
    const inCount = nIn.get(node.id) ?? 0;
    const ports = nodePorts(node, registry, options.skeleton, inCount, nOut.get(node.id) ?? 0);
    if (!outFlow.has(node.id)) outFlow.set(node.id, ports.outFlow);
    const own = targets.byNode.get(index) ?? [];
    const at = positions.get(node.id) ?? { x: 0, y: 0 };
    const duplicateOffset = firstIndex.get(node.id) === index ? 0 : 24 * index;
    return {
      id: nodeIds[index],
      type: flowNodeType(node.type),
      position: { x: at.x + duplicateOffset, y: at.y + duplicateOffset },
      data: {
        def: node,
        index,
        role: ports.role,
        subtitle: subtitle(node, ports.role, inCount),
        inputs: ports.inputs,
        outputs: ports.outputs,
        placed: layoutEntry(graph, node.id) === undefined ? 'auto' : 'layout',
        muted: isMuted(graph, node.id),
        solo: isSolo(graph, node.id),
        severity: worstSeverity(own),
        messages: own.map((d) => d.message),
      },
    };
  });
  const positionsInBlend = blendInputPositions(graph);
  const edgeIds = edgeFlowIds(graph);
  const edges: PoseFlowEdge[] = graph.edges.map((edge, index) => {
    const own = targets.byEdge.get(index) ?? [];
    const severity = worstSeverity(own);
    const known = firstIndex.has(edge.from) && firstIndex.has(edge.to);
    const position = positionsInBlend.get(index);
    const flow = outFlow.get(edge.from) ?? 'pose';
    const weightText = edge.weight === undefined ? '' : String(edge.weight);
    return {
      id: edgeIds[index],
      type: 'weighted',
      source: edge.from,
      target: edge.to,
      sourceHandle: 'out',
      targetHandle: position === undefined ? 'in' : blendInputHandle(position),
      hidden: !known,
      className: `pg-edge pg-edge--${flow}${severity === null ? '' : ` pg-edge--${severity}`}`,
      data: {
        def: edge, index, weightText, intoBlend: position !== undefined, flow, severity, messages: own.map((d) => d.message),
      },
    };
  });
  return { nodes, edges, graphDiagnostics: targets.graphLevel };
}
