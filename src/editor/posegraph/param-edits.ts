/**
 * Parameter edits as change objects: a parameter's default, and a new parameter (for a
 * weight expression that needs one). Live values while the scene plays are not edits of
 * the document; `<ParamSliders>` reports them through `onParam`.
 */
import type { ParamDef, PoseGraphDef } from '../../core/posegraph/index.ts';
import type { EditResult } from './node-edits.ts';

const PARAM_NAME = /^[A-Za-z_][A-Za-z0-9_]*$/;

/** The range a parameter's values take: its min and max, else [0, 1]. */
export function paramRange(def: ParamDef): { min: number; max: number } {
  return { min: def.min ?? 0, max: def.max ?? 1 };
}

/** Sets the default of parameter `name`; refused for an unknown name or a value out of its range. */
export function paramDefaultTransaction(graph: PoseGraphDef, name: string, value: number): EditResult {
  if (graph.params === undefined || !Object.hasOwn(graph.params, name)) return { ok: false, reason: `there is no parameter ${JSON.stringify(name)}` };
  const def = graph.params[name];
  const { min, max } = paramRange(def);
  if (!Number.isFinite(value) || value < min || value > max) return { ok: false, reason: `the default must be a number from ${min} to ${max}` };
  if (def.default === value) return { ok: false, reason: 'the default is unchanged' };
  return {
    ok: true,
    transaction: { label: `Default of ${name}`, changes: [{ op: 'set', path: ['params', name, 'default'], value, previous: def.default }] },
  };
}

/** Adds parameter `name` with `def`; refused for a name that is not an identifier or is taken. */
export function addParamTransaction(graph: PoseGraphDef, name: string, def: ParamDef = { default: 0 }): EditResult {
  if (!PARAM_NAME.test(name)) return { ok: false, reason: `${JSON.stringify(name)} is not a parameter name (letters, digits, _; not starting with a digit)` };
  const label = `Add parameter ${name}`;
  // a document straight from JSON may lack `params` (the schema defaults it to {})
  if (graph.params === undefined) return { ok: true, transaction: { label, changes: [{ op: 'set', path: ['params'], value: { [name]: def } }] } };
  if (Object.hasOwn(graph.params, name)) return { ok: false, reason: `there is a parameter ${JSON.stringify(name)} already` };
  return { ok: true, transaction: { label, changes: [{ op: 'set', path: ['params', name], value: def }] } };
}
