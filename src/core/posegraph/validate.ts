/**
 * Validation of a pose graph document (DESIGN.md section 4): the schema first, then the
 * structure, as named steps that each append catalogue diagnostics. An expected failure is
 * a result object, never a throw: any value that JSON can express comes back as diagnostics.
 *
 * Paths name the thing a diagnostic is about: `["nodes", i]` or `["edges", i]`, followed by
 * the field where one field is at fault (`["edges", 2, "weight"]`). Messages name node ids.
 */
import type { PoseNodeRegistry } from '../coordinator/pose-node-types.ts';
import { diagnostic, hasErrors, type Diagnostic } from '../diagnostics/index.ts';
import { maskFromList, type SkeletonDef } from '../skeleton/index.ts';
import type { z } from '../zod.ts';
import {
  buildGraphStructure, cycleInComponent, cyclicComponents, reachesNode, type GraphStructure,
} from './graph-structure.ts';
import { PoseGraphSchema, type PoseGraphDef, type PoseGraphEdge } from './schema.ts';
import { parseWeightExpr, weightExprParams } from './weight-expr.ts';

/** The result of validation: the parsed graph when nothing is an error, else diagnostics. */
export type PoseGraphValidation =
  | { readonly ok: true; readonly graph: PoseGraphDef; readonly diagnostics: Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

type Path = (string | number)[];

/** What every structural step sees. */
interface Ctx {
  readonly graph: PoseGraphDef;
  readonly registry: PoseNodeRegistry;
  readonly skeleton: SkeletonDef | undefined;
  readonly s: GraphStructure;
  /** Per node: 1 for a node whose id duplicates an earlier node's (checked no further). */
  readonly duplicate: Uint8Array;
  /** Index of the first output node, or -1. */
  readonly output: number;
  readonly out: Diagnostic[];
}

const q = (s: string): string => JSON.stringify(s.length > 64 ? `${s.slice(0, 61)}...` : s);

const inputs = (n: number): string => (n === 1 ? '1 input' : `${n} inputs`);

function edgeName(edge: PoseGraphEdge): string {
  return `${q(edge.from)} -> ${q(edge.to)}`;
}

/** Zod's messages, each with its path inside the checked value, joined for one diagnostic. */
function zodMessages(error: z.ZodError): string {
  return error.issues
    .map((i) => (i.path.length > 0 ? `${i.path.map(String).join('.')}: ${i.message}` : i.message))
    .join('; ');
}

/** Names the node or edge a schema path points into, from the raw (unparsed) document. */
function describeRaw(doc: unknown, path: readonly PropertyKey[]): string {
  if (path.length < 2 || typeof path[1] !== 'number' || doc === null || typeof doc !== 'object') return '';
  const list = (doc as Record<string, unknown>)[String(path[0])];
  if (!Array.isArray(list)) return '';
  const item: unknown = list[path[1]];
  if (item === null || typeof item !== 'object') return '';
  const rec = item as Record<string, unknown>;
  if (path[0] === 'nodes' && typeof rec.id === 'string') return ` (node ${q(rec.id)})`;
  if (path[0] === 'edges' && typeof rec.from === 'string' && typeof rec.to === 'string') {
    return ` (edge ${q(rec.from)} -> ${q(rec.to)})`;
  }
  return '';
}

function schemaDiagnostics(doc: unknown, error: z.ZodError): Diagnostic[] {
  return error.issues.map((issue) => {
    const path: Path = issue.path.map((k) => (typeof k === 'number' ? k : String(k)));
    const where = path.length > 0 ? path.join('.') : 'document';
    return diagnostic('posegraph/schema', path, `${where}${describeRaw(doc, issue.path)}: ${issue.message}`);
  });
}

function checkDuplicateNodes(ctx: Ctx): void {
  const { graph, s, duplicate, out } = ctx;
  for (let i = 0; i < graph.nodes.length; i++) {
    const first = s.indexOf.get(graph.nodes[i].id) ?? i;
    if (first === i) continue;
    duplicate[i] = 1;
    out.push(diagnostic('posegraph/duplicate-node', ['nodes', i],
      `node ${q(graph.nodes[i].id)} has the same id as nodes[${first}]`));
  }
}

function checkEdgeEnds(ctx: Ctx): void {
  const { graph, s, out } = ctx;
  for (let e = 0; e < graph.edges.length; e++) {
    const edge = graph.edges[e];
    const [from, to] = s.endpoints[e];
    if (from < 0) out.push(diagnostic('posegraph/unknown-node', ['edges', e, 'from'], `edge ${edgeName(edge)} comes from unknown node ${q(edge.from)}`));
    if (to < 0) out.push(diagnostic('posegraph/unknown-node', ['edges', e, 'to'], `edge ${edgeName(edge)} goes to unknown node ${q(edge.to)}`));
    if (from >= 0 && graph.nodes[from].type === 'output') {
      out.push(diagnostic('posegraph/output-edge', ['edges', e], `edge ${edgeName(edge)} leaves the output node ${q(edge.from)}`));
    }
  }
}

function checkCycles(ctx: Ctx): void {
  const { graph, s, out } = ctx;
  for (const component of cyclicComponents(s)) {
    const cycle = cycleInComponent(s, component);
    const ids = cycle.map((i) => q(graph.nodes[i].id));
    const others = component.length > cycle.length ? ` (component of ${component.length} nodes)` : '';
    out.push(diagnostic('posegraph/cycle', ['nodes', cycle[0]],
      `cycle: ${[...ids, ids[0]].join(' -> ')}${others}`));
  }
}

function checkOutputs(ctx: Ctx): void {
  const { graph, s, duplicate, output, out } = ctx;
  if (output < 0) {
    out.push(diagnostic('posegraph/missing-output', ['nodes'], 'the graph has no output node'));
    return;
  }
  for (let i = output + 1; i < graph.nodes.length; i++) {
    if (graph.nodes[i].type === 'output' && duplicate[i] === 0) {
      out.push(diagnostic('posegraph/second-output', ['nodes', i],
        `node ${q(graph.nodes[i].id)} is a second output; the output is ${q(graph.nodes[output].id)}`));
    }
  }
  const nIn = s.inputEdges[output].length;
  if (nIn !== 1) {
    out.push(diagnostic('posegraph/output-inputs', ['nodes', output],
      `output node ${q(graph.nodes[output].id)} has ${inputs(nIn)}; it needs exactly one`));
  }
}

function checkChoreographer(ctx: Ctx, i: number): void {
  const { graph, registry, skeleton, s, out } = ctx;
  const node = graph.nodes[i];
  if (node.type !== 'choreographer') return;
  const type = registry.choreographers.get(node.choreographer);
  if (type === undefined) {
    out.push(diagnostic('posegraph/unknown-choreographer', ['nodes', i, 'choreographer'],
      `node ${q(node.id)} names unknown choreographer type ${q(node.choreographer)}`));
  } else {
    const nIn = s.inputEdges[i].length;
    if (type.kind === 'generator' && nIn > 0) {
      out.push(diagnostic('posegraph/generator-input', ['nodes', i],
        `generator ${q(node.id)} (${q(type.type)}) has ${inputs(nIn)}; a generator takes none`));
    } else if (type.kind === 'transformer' && nIn !== 1) {
      out.push(diagnostic('posegraph/transformer-inputs', ['nodes', i],
        `transformer ${q(node.id)} (${q(type.type)}) has ${inputs(nIn)}; it needs exactly one`));
    }
    const parsed = type.paramsSchema.safeParse(node.params ?? {});
    if (!parsed.success) {
      out.push(diagnostic('posegraph/choreographer-params', ['nodes', i, 'params'],
        `node ${q(node.id)} (${q(type.type)}): ${zodMessages(parsed.error)}`));
    }
  }
  if (skeleton !== undefined && node.joints !== undefined) {
    for (let k = 0; k < node.joints.length; k++) {
      if (maskFromList(skeleton, [node.joints[k]]).unknown.length === 0) continue;
      out.push(diagnostic('posegraph/unknown-joint', ['nodes', i, 'joints', k],
        `node ${q(node.id)} lists joint ${q(node.joints[k])}, which the skeleton does not have`));
    }
  }
}

function checkBlend(ctx: Ctx, i: number): void {
  const { graph, s, out } = ctx;
  const node = graph.nodes[i];
  if (node.type !== 'blend') return;
  const inputs = s.inputEdges[i];
  if (inputs.length === 0) {
    out.push(diagnostic('posegraph/blend-inputs', ['nodes', i], `blend ${q(node.id)} has no inputs`));
    return;
  }
  const byIndex = new Map<number, number>();
  for (const e of inputs) {
    const index = graph.edges[e].input;
    if (index === undefined) continue;
    const first = byIndex.get(index);
    if (first === undefined) {
      byIndex.set(index, e);
      continue;
    }
    out.push(diagnostic('posegraph/duplicate-input-index', ['edges', e, 'input'],
      `edge ${edgeName(graph.edges[e])} uses input ${index} of blend ${q(node.id)}, as edges[${first}] does`));
  }
}

function checkFilterOrProbe(ctx: Ctx, i: number): void {
  const { graph, registry, s, out } = ctx;
  const node = graph.nodes[i];
  if (node.type !== 'filter' && node.type !== 'probe') return;
  const isFilter = node.type === 'filter';
  const typeName = isFilter ? node.filter : node.probe;
  const type = isFilter ? registry.filters.get(typeName) : registry.probes.get(typeName);
  if (!type) {
    out.push(diagnostic('posegraph/unknown-filter', ['nodes', i, node.type],
      `${node.type} ${q(node.id)} names unknown ${node.type} type ${q(typeName)}`));
  } else {
    const parsed = type.paramsSchema.safeParse(node.params ?? {});
    if (!parsed.success) {
      out.push(diagnostic('posegraph/node-params', ['nodes', i, 'params'],
        `${node.type} ${q(node.id)} (${q(typeName)}): ${zodMessages(parsed.error)}`));
    }
  }
  const nIn = s.inputEdges[i].length;
  if (nIn !== 1) {
    out.push(diagnostic('posegraph/single-input', ['nodes', i],
      `${node.type} ${q(node.id)} has ${inputs(nIn)}; it needs exactly one`));
  }
}

function checkNodes(ctx: Ctx): void {
  for (let i = 0; i < ctx.graph.nodes.length; i++) {
    if (ctx.duplicate[i] === 1) continue;
    checkChoreographer(ctx, i);
    checkBlend(ctx, i);
    checkFilterOrProbe(ctx, i);
  }
}

function checkEdgeWeights(ctx: Ctx): void {
  const { graph, s, out } = ctx;
  for (let e = 0; e < graph.edges.length; e++) {
    const edge = graph.edges[e];
    const to = s.endpoints[e][1];
    const intoBlend = to >= 0 && graph.nodes[to].type === 'blend';
    const intoKnown = to >= 0;
    if (edge.weight !== undefined) {
      const parsed = parseWeightExpr(edge.weight);
      if (!parsed.ok) {
        out.push(diagnostic('posegraph/weight-syntax', ['edges', e, 'weight'],
          `edge ${edgeName(edge)}: weight ${q(String(edge.weight))}: ${parsed.error} at offset ${parsed.offset}`));
      } else {
        for (const name of new Set(weightExprParams(parsed.expr))) {
          if (Object.hasOwn(graph.params, name)) continue;
          out.push(diagnostic('posegraph/unknown-param', ['edges', e, 'weight'],
            `edge ${edgeName(edge)}: weight names unknown parameter ${q(name)}`));
        }
      }
      if (intoKnown && !intoBlend) {
        out.push(diagnostic('posegraph/weight-ignored', ['edges', e, 'weight'],
          `edge ${edgeName(edge)} enters ${graph.nodes[to].type} ${q(edge.to)}, not a blend; its weight is ignored`));
      }
    }
    if (edge.additive !== undefined && intoKnown && !intoBlend) {
      out.push(diagnostic('posegraph/additive-ignored', ['edges', e, 'additive'],
        `edge ${edgeName(edge)} enters ${graph.nodes[to].type} ${q(edge.to)}, not a blend; "additive" is ignored`));
    }
  }
}

/**
 * Every node must reach the output, except a probe with no outgoing edge (a terminal sink:
 * it reads a pose and broadcasts, nothing downstream needs it) and the extra outputs that
 * `second-output` already reports. The nodes feeding a sink probe must still reach the output.
 */
function checkReachability(ctx: Ctx): void {
  const { graph, s, duplicate, output, out } = ctx;
  if (output < 0) return;
  const reach = reachesNode(s, output);
  for (let i = 0; i < graph.nodes.length; i++) {
    const node = graph.nodes[i];
    if (reach[i] === 1 || duplicate[i] === 1 || node.type === 'output') continue;
    if (node.type === 'probe' && s.outputEdges[i].length === 0) continue;
    out.push(diagnostic('posegraph/unreachable', ['nodes', i],
      `${node.type} ${q(node.id)} cannot reach the output ${q(graph.nodes[output].id)}`));
  }
}

/**
 * Validates a pose graph document: `PoseGraphSchema` first (each zod issue becomes a
 * `posegraph/schema` diagnostic at the issue's path), then the structure (duplicate ids,
 * unknown nodes and types, cycles, input counts per node kind, the one output, weight
 * expressions and their parameters, choreographer params against the type's schema,
 * reachability) and, when `skeleton` is given, the joint names of choreographer nodes.
 *
 * Returns `ok: true` with the parsed graph (schema defaults filled in) when no diagnostic is
 * an error; warnings (`weight-ignored`, `additive-ignored`) may accompany it. Never throws
 * for a value JSON can express; a registry whose own schemas throw is a programmer error.
 */
export function validatePoseGraph(doc: unknown, registry: PoseNodeRegistry, skeleton?: SkeletonDef): PoseGraphValidation {
  const parsed = PoseGraphSchema.safeParse(doc);
  if (!parsed.success) return { ok: false, diagnostics: schemaDiagnostics(doc, parsed.error) };
  const graph = parsed.data;
  const s = buildGraphStructure(graph);
  const ctx: Ctx = {
    graph, registry, skeleton, s,
    duplicate: new Uint8Array(graph.nodes.length),
    output: graph.nodes.findIndex((node) => node.type === 'output'),
    out: [],
  };
  checkDuplicateNodes(ctx);
  checkEdgeEnds(ctx);
  checkCycles(ctx);
  checkOutputs(ctx);
  checkNodes(ctx);
  checkEdgeWeights(ctx);
  checkReachability(ctx);
  const diagnostics = ctx.out;
  return hasErrors(diagnostics) ? { ok: false, diagnostics } : { ok: true, graph, diagnostics };
}

/**
 * Parses JSON text and validates it as a pose graph. Text that is not JSON gives one
 * `posegraph/schema` diagnostic at the empty path; nothing throws.
 */
export function parsePoseGraph(json: string, registry: PoseNodeRegistry, skeleton?: SkeletonDef): PoseGraphValidation {
  let doc: unknown;
  try {
    doc = JSON.parse(json);
  } catch (err) {
    const reason = err instanceof Error ? err.message : String(err);
    return { ok: false, diagnostics: [diagnostic('posegraph/schema', [], `the text is not JSON: ${reason}`)] };
  }
  return validatePoseGraph(doc, registry, skeleton);
}

/**
 * The JSON text of a pose graph: `JSON.stringify` with a 2-space indent. Keys come in the
 * schema's order when the graph matches the schema (so the same graph always gives the same
 * text however it was built), else in the object's own order. `parsePoseGraph` of the text
 * gives back a graph deep-equal to a schema-valid `graph`.
 */
export function serializePoseGraph(graph: PoseGraphDef): string {
  const canonical = PoseGraphSchema.safeParse(graph);
  return JSON.stringify(canonical.success ? canonical.data : graph, null, 2);
}
