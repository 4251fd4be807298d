/**
 * Compiles a validated pose graph into a flat plan over preallocated pose slots
 * (DESIGN.md section 4). The plan is data only: node order, slot numbers, contribution masks,
 * blend layouts and weight programs. The coordinator instantiates choreographers over it.
 *
 * Slots: every choreographer, blend and filter node writes its own slot; a probe and the
 * output read their input's slot and write none (a probe passes its input through).
 */
import { createBlendLayout, type BlendLayout } from '../pose/index.ts';
import { DEFAULT_EPSILON, DEFAULT_PARAM_RATE } from '../pose/index.ts';
import { maskFromList, type SkeletonDef } from '../skeleton/index.ts';
import type { PoseNodeRegistry } from '../coordinator/pose-node-types.ts';
import type { ChoreographerKind } from '../coordinator/choreographer.ts';
import type { PoseGraphDef } from './schema.ts';
import { parseWeightExpr } from './weight-expr.ts';

/** Parameter tables: names, defaults, smoothing rates and clamp bounds, by index. */
export interface CompiledParams {
  readonly names: readonly string[];
  readonly defaults: Float64Array;
  readonly rates: Float64Array;
  readonly lo: Float64Array;
  readonly hi: Float64Array;
}

/**
 * Weight programs for every blend input, flattened: input k (over all blends) has weight
 * constant[k] * product over f in [start[k], start[k] + count[k]) of
 * (complement[f] ? 1 - p[param[f]] : p[param[f]]).
 */
export interface WeightProgram {
  readonly constant: Float64Array;
  readonly start: Int32Array;
  readonly count: Int32Array;
  readonly param: Int32Array;
  readonly complement: Uint8Array;
}

/** One choreographer node in the plan. */
export interface PlanChoreographer {
  readonly nodeId: string;
  readonly type: string;
  readonly kind: ChoreographerKind;
  readonly params: unknown;
  readonly mask: Uint8Array;
  readonly slot: number;
  /** The input's slot for a transformer, -1 for a generator. */
  readonly inputSlot: number;
}

/** One blend node in the plan. */
export interface PlanBlend {
  readonly nodeId: string;
  readonly slot: number;
  readonly inputSlots: Int32Array;
  /** Index of this blend's first input in the weight program. */
  readonly weightBase: number;
  readonly layout: BlendLayout;
}

/** A filter or probe node in the plan. */
export interface PlanPoseNode {
  readonly nodeId: string;
  readonly type: string;
  readonly params: unknown;
  /** The slot it writes (filters) or -1 (probes). */
  readonly slot: number;
  readonly inputSlot: number;
}

/** One step of a frame, in order. `index` points into the plan's list for that kind. */
export interface PlanOp {
  readonly op: 'choreographer' | 'blend' | 'filter' | 'probe';
  readonly index: number;
}

/** The compiled plan. */
export interface CompiledGraph {
  readonly nJoints: number;
  readonly nSlots: number;
  readonly params: CompiledParams;
  readonly weights: WeightProgram;
  readonly choreographers: readonly PlanChoreographer[];
  readonly blends: readonly PlanBlend[];
  readonly filters: readonly PlanPoseNode[];
  readonly probes: readonly PlanPoseNode[];
  readonly ops: readonly PlanOp[];
  /** The slot the output reads: the final pose. */
  readonly outputSlot: number;
  /** Each slot's contribution mask: the joints whose values it brings to a blend. */
  readonly contributions: readonly Uint8Array[];
  /** Share propagation (see shares.ts): per slot, what feeds it. */
  readonly slotProducers: readonly SlotProducer[];
  readonly lodThreshold: number;
  readonly epsilon: number;
}

/** How a slot's value was produced, for share propagation. */
export type SlotProducer =
  | { readonly kind: 'choreographer'; readonly index: number; readonly inputSlot: number }
  | { readonly kind: 'blend'; readonly index: number }
  | { readonly kind: 'filter'; readonly inputSlot: number };

/** Order nodes topologically (Kahn), ties broken by their order in the document. */
export function topologicalOrder(graph: PoseGraphDef): string[] | null {
  const ids = graph.nodes.map((n) => n.id);
  const indeg = new Map<string, number>(ids.map((id) => [id, 0]));
  const out = new Map<string, string[]>(ids.map((id) => [id, []]));
  for (const e of graph.edges) {
    if (!indeg.has(e.from) || !indeg.has(e.to)) continue;
    indeg.set(e.to, (indeg.get(e.to) ?? 0) + 1);
    out.get(e.from)?.push(e.to);
  }
  const order: string[] = [];
  const ready = ids.filter((id) => indeg.get(id) === 0);
  const rank = new Map(ids.map((id, i) => [id, i]));
  while (ready.length > 0) {
    ready.sort((a, b) => (rank.get(a) ?? 0) - (rank.get(b) ?? 0));
    const id = ready.shift() as string;
    order.push(id);
    for (const to of out.get(id) ?? []) {
      const d = (indeg.get(to) ?? 0) - 1;
      indeg.set(to, d);
      if (d === 0) ready.push(to);
    }
  }
  return order.length === ids.length ? order : null;
}

/**
 * Compiles a graph that {@link validatePoseGraph} accepted. Throws `[posegraph]` errors on
 * what validation should have refused (a programmer error to compile an unvalidated graph).
 * Bind-time: allocates.
 */
export function compilePoseGraph(graph: PoseGraphDef, registry: PoseNodeRegistry, skeleton: SkeletonDef): CompiledGraph {
  const nJoints = skeleton.parents.length;
  const epsilon = graph.epsilon ?? DEFAULT_EPSILON;
  const params = compileParams(graph, epsilon);
  const paramIndex = new Map(params.names.map((n, i) => [n, i]));
  const order = topologicalOrder(graph);
  if (order === null) throw new Error('[posegraph] cannot compile a graph with a cycle');
  const byId = new Map(graph.nodes.map((n) => [n.id, n]));
  const inputsOf = new Map<string, typeof graph.edges>();
  for (const e of graph.edges) {
    const list = inputsOf.get(e.to) ?? [];
    list.push(e);
    inputsOf.set(e.to, list);
  }
  const slotOf = new Map<string, number>();
  const contributions: Uint8Array[] = [];
  const slotProducers: SlotProducer[] = [];
  const choreographers: PlanChoreographer[] = [];
  const blends: PlanBlend[] = [];
  const filters: PlanPoseNode[] = [];
  const probes: PlanPoseNode[] = [];
  const ops: PlanOp[] = [];
  const wConst: number[] = [], wStart: number[] = [], wCount: number[] = [], wParam: number[] = [], wComp: number[] = [];
  let outputSlot = -1;
  const newSlot = (mask: Uint8Array, producer: SlotProducer): number => {
    contributions.push(mask);
    slotProducers.push(producer);
    return contributions.length - 1;
  };
  const inputSlotOf = (id: string): number => {
    const edges = inputsOf.get(id) ?? [];
    if (edges.length !== 1) throw new Error(`[posegraph] node "${id}" needs exactly one input`);
    const s = slotOf.get(edges[0].from);
    if (s === undefined) throw new Error(`[posegraph] node "${id}" reads "${edges[0].from}", which has no pose`);
    return s;
  };
  for (const id of order) {
    const node = byId.get(id);
    if (!node) continue;
    switch (node.type) {
      case 'choreographer': {
        const type = registry.choreographers.get(node.choreographer);
        if (!type) throw new Error(`[posegraph] unknown choreographer type "${node.choreographer}"`);
        const parsed = type.paramsSchema.safeParse(node.params ?? {});
        if (!parsed.success) throw new Error(`[posegraph] invalid params for "${id}"`);
        let mask = type.defaultJoints(skeleton, parsed.data);
        if (node.joints) mask = maskFromList(skeleton, node.joints).mask;
        const inputSlot = type.kind === 'transformer' ? inputSlotOf(id) : -1;
        const index = choreographers.length;
        const slot = newSlot(mask, { kind: 'choreographer', index, inputSlot });
        choreographers.push({ nodeId: id, type: type.type, kind: type.kind, params: parsed.data, mask, slot, inputSlot });
        slotOf.set(id, slot);
        ops.push({ op: 'choreographer', index });
        break;
      }
      case 'blend': {
        const edges = orderBlendInputs(inputsOf.get(id) ?? []);
        if (edges.length === 0) throw new Error(`[posegraph] blend "${id}" has no inputs`);
        const inputSlots = new Int32Array(edges.length);
        const masks: Uint8Array[] = [];
        const additive: boolean[] = [];
        const weightBase = wConst.length;
        for (let i = 0; i < edges.length; i++) {
          const e = edges[i];
          const s = slotOf.get(e.from);
          if (s === undefined) throw new Error(`[posegraph] blend "${id}" reads "${e.from}", which has no pose`);
          inputSlots[i] = s;
          masks.push(contributions[s]);
          additive.push(e.additive === true);
          const parsed = parseWeightExpr(e.weight);
          if (!parsed.ok) throw new Error(`[posegraph] bad weight on edge ${e.from} -> ${id}: ${parsed.error}`);
          wConst.push(parsed.expr.constant);
          wStart.push(wParam.length);
          wCount.push(parsed.expr.factors.length);
          for (const f of parsed.expr.factors) {
            const p = paramIndex.get(f.param);
            if (p === undefined) throw new Error(`[posegraph] unknown parameter "${f.param}" on edge ${e.from} -> ${id}`);
            wParam.push(p);
            wComp.push(f.complement ? 1 : 0);
          }
        }
        const layout = createBlendLayout(masks, additive, node.accurateSteps ?? 0);
        const union = new Uint8Array(nJoints);
        for (let i = 0; i < masks.length; i++) for (let j = 0; j < nJoints; j++) union[j] |= masks[i][j];
        const index = blends.length;
        const slot = newSlot(union, { kind: 'blend', index });
        blends.push({ nodeId: id, slot, inputSlots, weightBase, layout });
        slotOf.set(id, slot);
        ops.push({ op: 'blend', index });
        break;
      }
      case 'filter': {
        const type = registry.filters.get(node.filter);
        if (!type) throw new Error(`[posegraph] unknown filter type "${node.filter}"`);
        const parsed = type.paramsSchema.safeParse(node.params ?? {});
        if (!parsed.success) throw new Error(`[posegraph] invalid params for filter "${id}"`);
        const inputSlot = inputSlotOf(id);
        const slot = newSlot(contributions[inputSlot], { kind: 'filter', inputSlot });
        filters.push({ nodeId: id, type: node.filter, params: parsed.data, slot, inputSlot });
        slotOf.set(id, slot);
        ops.push({ op: 'filter', index: filters.length - 1 });
        break;
      }
      case 'probe': {
        const type = registry.probes.get(node.probe);
        if (!type) throw new Error(`[posegraph] unknown probe type "${node.probe}"`);
        const parsed = type.paramsSchema.safeParse(node.params ?? {});
        if (!parsed.success) throw new Error(`[posegraph] invalid params for probe "${id}"`);
        const inputSlot = inputSlotOf(id);
        probes.push({ nodeId: id, type: node.probe, params: parsed.data, slot: -1, inputSlot });
        slotOf.set(id, inputSlot);
        ops.push({ op: 'probe', index: probes.length - 1 });
        break;
      }
      case 'output':
        outputSlot = inputSlotOf(id);
        break;
    }
  }
  if (outputSlot < 0) throw new Error('[posegraph] the graph has no output');
  return {
    nJoints,
    nSlots: contributions.length,
    params,
    weights: {
      constant: Float64Array.from(wConst), start: Int32Array.from(wStart), count: Int32Array.from(wCount),
      param: Int32Array.from(wParam), complement: Uint8Array.from(wComp),
    },
    choreographers, blends, filters, probes, ops, outputSlot, contributions, slotProducers,
    lodThreshold: graph.lodThreshold ?? 0.01,
    epsilon,
  };
}

/** A blend's inputs in order: explicit `input` indices first by index, then the rest in list order. */
export function orderBlendInputs<E extends { input?: number }>(edges: readonly E[]): E[] {
  const indexed = edges.filter((e) => e.input !== undefined).sort((a, b) => (a.input ?? 0) - (b.input ?? 0));
  return [...indexed, ...edges.filter((e) => e.input === undefined)];
}

function compileParams(graph: PoseGraphDef, epsilon: number): CompiledParams {
  const names = Object.keys(graph.params).sort();
  const n = names.length;
  const defaults = new Float64Array(n), rates = new Float64Array(n), lo = new Float64Array(n), hi = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const def = graph.params[names[i]];
    const bounded = def.min !== undefined || def.max !== undefined;
    lo[i] = bounded ? (def.min ?? -Infinity) : epsilon;
    hi[i] = bounded ? (def.max ?? Infinity) : 1 - epsilon;
    rates[i] = def.rate ?? DEFAULT_PARAM_RATE;
    defaults[i] = Math.min(hi[i], Math.max(lo[i], def.default));
  }
  return { names, defaults, rates, lo, hi };
}
