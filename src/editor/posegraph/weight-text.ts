/**
 * Checking a weight expression typed into the editor before it is committed: it must parse
 * (weight-expr.ts) and name only parameters the graph defines. An empty text means "no
 * weight" (weight 1 into a blend).
 */
import { parseWeightExpr, weightExprParams, type ParamDef } from '../../core/posegraph/index.ts';

/** The verdict on a typed weight: the value to store (undefined: none), or why not. */
export type WeightTextCheck =
  | { readonly ok: true; readonly weight: string | undefined }
  | { readonly ok: false; readonly error: string };

/** Checks `text` against the graph's `params`; surrounding spaces are dropped. */
export function checkWeightText(text: string, params: Readonly<Record<string, ParamDef>>): WeightTextCheck {
  const source = text.trim();
  if (source === '') return { ok: true, weight: undefined };
  const parsed = parseWeightExpr(source);
  if (!parsed.ok) return { ok: false, error: `${parsed.error} (at character ${parsed.offset + 1})` };
  const unknown = [...new Set(weightExprParams(parsed.expr))].filter((name) => !Object.hasOwn(params, name));
  if (unknown.length > 0) {
    const known = Object.keys(params);
    const names = unknown.map((n) => JSON.stringify(n)).join(', ');
    const list = known.length === 0 ? 'the graph has no parameters' : `known: ${known.join(', ')}`;
    return { ok: false, error: `unknown parameter${unknown.length > 1 ? 's' : ''} ${names} (${list})` };
  }
  return { ok: true, weight: source };
}
