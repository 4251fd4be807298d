/**
 * Weight expressions (DESIGN.md section 3): a product of factors, each a number, a parameter
 * name `p`, or its complement `(1-p)`, e.g. `"(1-wg)*(1-ws)"` or `"0.5*wz"`. Parsed once into
 * a small data structure and evaluated without eval.
 */

/** A parsed weight: constant * product over factors of (complement ? 1 - p : p). */
export interface WeightExpr {
  readonly constant: number;
  readonly factors: readonly { readonly param: string; readonly complement: boolean }[];
}

/** The result of parsing: the expression, or an error with the character offset. */
export type WeightParseResult =
  | { readonly ok: true; readonly expr: WeightExpr }
  | { readonly ok: false; readonly error: string; readonly offset: number };

const IDENT = /[A-Za-z_][A-Za-z0-9_]*/y;
const NUMBER = /(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;
const MAX_FACTORS = 64;

/** Parses a weight expression; a number or an absent weight means a constant. */
export function parseWeightExpr(source: string | number | undefined): WeightParseResult {
  if (source === undefined) return { ok: true, expr: { constant: 1, factors: [] } };
  if (typeof source === 'number') {
    if (!Number.isFinite(source) || source < 0) return { ok: false, error: 'a weight must be a finite number >= 0', offset: 0 };
    return { ok: true, expr: { constant: source, factors: [] } };
  }
  let pos = 0;
  let constant = 1;
  const factors: { param: string; complement: boolean }[] = [];
  const skip = (): void => {
    while (pos < source.length && (source[pos] === ' ' || source[pos] === '\t')) pos++;
  };
  const match = (re: RegExp): string | null => {
    re.lastIndex = pos;
    const m = re.exec(source);
    if (!m) return null;
    pos += m[0].length;
    return m[0];
  };
  for (;;) {
    skip();
    if (factors.length >= MAX_FACTORS) return { ok: false, error: `more than ${MAX_FACTORS} factors`, offset: pos };
    const start = pos;
    if (source[pos] === '(') {
      pos++;
      skip();
      if (match(NUMBER) !== '1') return { ok: false, error: 'expected "(1-name)"', offset: start };
      skip();
      if (source[pos] !== '-') return { ok: false, error: 'expected "-" in "(1-name)"', offset: pos };
      pos++;
      skip();
      const name = match(IDENT);
      if (name === null) return { ok: false, error: 'expected a parameter name in "(1-name)"', offset: pos };
      skip();
      if (source[pos] !== ')') return { ok: false, error: 'expected ")"', offset: pos };
      pos++;
      factors.push({ param: name, complement: true });
    } else {
      const num = match(NUMBER);
      if (num !== null) {
        constant *= Number(num);
      } else {
        const name = match(IDENT);
        if (name === null) return { ok: false, error: 'expected a number, a parameter or "(1-name)"', offset: start };
        factors.push({ param: name, complement: false });
      }
    }
    skip();
    if (pos >= source.length) break;
    if (source[pos] !== '*') return { ok: false, error: 'expected "*" between factors', offset: pos };
    pos++;
  }
  if (!Number.isFinite(constant)) return { ok: false, error: 'the constant is not finite', offset: 0 };
  return { ok: true, expr: { constant, factors } };
}

/** Writes the canonical text of an expression (the inverse of parsing, up to spacing). */
export function formatWeightExpr(expr: WeightExpr): string {
  const parts: string[] = [];
  if (expr.constant !== 1 || expr.factors.length === 0) parts.push(String(expr.constant));
  for (const f of expr.factors) parts.push(f.complement ? `(1-${f.param})` : f.param);
  return parts.join('*');
}

/** The parameter names an expression uses. */
export function weightExprParams(expr: WeightExpr): string[] {
  return expr.factors.map((f) => f.param);
}
