/**
 * Text fields for argument values: `parsePortInput` reads what a user typed into a port's
 * field as the JSON value its type wants (a number, `x, y, z` for a point, a list of
 * numbers, true / false, an id, a JSON object for a record), or a `$name` reference;
 * `formatPortInput` writes a value back as such text. A text that cannot be read is refused
 * with a reason; whether a readable value fits the port is for validation to say.
 */
import type { ArgJson, PortType } from '../../behavior/tree/index.ts';
import { PARAM_NAME } from './params-edits.ts';

/** The result of reading a field: a value, undefined for an empty field (clear it), or a refusal. */
export type PortInput =
  | { readonly ok: true; readonly value: ArgJson | undefined }
  | { readonly ok: false; readonly reason: string };

function numbers(text: string): number[] | null {
  const inner = text.replace(/^[[(]\s*/, '').replace(/\s*[\])]$/, '').trim();
  if (inner === '') return [];
  const parts = inner.split(/[\s,;]+/);
  const out = parts.map(Number);
  return out.every((x) => Number.isFinite(x)) && parts.every((p) => p !== '') ? out : null;
}

/** Reads a field's text as a value for a port of type `type` (undefined: an argument the type does not declare). */
export function parsePortInput(text: string, type: PortType | undefined): PortInput {
  const t = text.trim();
  if (t === '') return { ok: true, value: undefined };
  if (t.startsWith('$')) {
    return PARAM_NAME.test(t.slice(1)) ? { ok: true, value: t } : { ok: false, reason: `${t} is not a parameter reference ($ and a name)` };
  }
  switch (type) {
    case 'number': {
      const n = Number(t);
      return Number.isFinite(n) ? { ok: true, value: n } : { ok: false, reason: `${t} is not a number` };
    }
    case 'boolean':
      if (t === 'true' || t === 'false') return { ok: true, value: t === 'true' };
      return { ok: false, reason: 'true or false' };
    case 'point': {
      const p = numbers(t);
      return p !== null && p.length === 3 ? { ok: true, value: p } : { ok: false, reason: 'a point is three numbers: x, y, z' };
    }
    case 'numbers': {
      const p = numbers(t);
      return p !== null ? { ok: true, value: p } : { ok: false, reason: 'a list of numbers, separated by commas' };
    }
    case 'target': {
      const p = numbers(t);
      if (p !== null && p.length === 3) return { ok: true, value: p };
      return /^[-\d.,\s[\]()]+$/.test(t) ? { ok: false, reason: 'a point is three numbers: x, y, z' } : { ok: true, value: t };
    }
    case 'record':
    case undefined: {
      try {
        const v = JSON.parse(t) as ArgJson;
        if (type === 'record' && (v === null || typeof v !== 'object' || Array.isArray(v))) return { ok: false, reason: 'a JSON object: {"key": value}' };
        return { ok: true, value: v };
      } catch {
        return type === 'record' ? { ok: false, reason: 'a JSON object: {"key": value}' } : { ok: true, value: t };
      }
    }
    default:
      return { ok: true, value: t };
  }
}

/** A value as the text its field shows ('' for none). */
export function formatPortInput(value: ArgJson | undefined): string {
  if (value === undefined) return '';
  if (typeof value === 'string') return value;
  if (typeof value === 'number' || typeof value === 'boolean') return String(value);
  if (Array.isArray(value) && value.every((x) => typeof x === 'number')) return value.join(', ');
  return JSON.stringify(value);
}
