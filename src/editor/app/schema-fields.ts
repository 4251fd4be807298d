/**
 * A generic form from a zod schema, by way of its JSON Schema (zod's `toJSONSchema`, input
 * side): one field per top-level property of an object schema, as a number (with its range),
 * a whole number, a yes/no, one of an enum, a string, or JSON text for anything else (arrays,
 * nested objects). `readField` parses a field's text back; the registry's schema has the last
 * word when the document is validated.
 */
import { z } from '../../core/zod.ts';

/** One field of the form. */
export type FieldSpec =
  | { readonly name: string; readonly kind: 'number' | 'integer'; readonly min?: number; readonly max?: number; readonly default?: number; readonly description?: string }
  | { readonly name: string; readonly kind: 'boolean'; readonly default?: boolean; readonly description?: string }
  | { readonly name: string; readonly kind: 'enum'; readonly options: readonly string[]; readonly default?: string; readonly description?: string }
  | { readonly name: string; readonly kind: 'string'; readonly default?: string; readonly description?: string }
  | { readonly name: string; readonly kind: 'json'; readonly default?: unknown; readonly description?: string };

type JsonSchema = { readonly [key: string]: unknown };

const isObject = (v: unknown): v is JsonSchema => typeof v === 'object' && v !== null && !Array.isArray(v);
const num = (v: unknown): number | undefined => (typeof v === 'number' ? v : undefined);

/** The field of one property schema. */
function fieldOf(name: string, p: JsonSchema): FieldSpec {
  const description = typeof p.description === 'string' ? p.description : undefined;
  const base = { name, ...(description !== undefined ? { description } : {}) };
  const withDefault = <T>(ok: (v: unknown) => v is T) => (ok(p.default) ? { default: p.default } : {});
  if (Array.isArray(p.enum) && p.enum.every((e) => typeof e === 'string')) {
    return { ...base, kind: 'enum', options: p.enum as string[], ...withDefault((v): v is string => typeof v === 'string') };
  }
  if (p.type === 'number' || p.type === 'integer') {
    const min = num(p.minimum), max = num(p.maximum);
    return {
      ...base, kind: p.type, ...(min !== undefined ? { min } : {}), ...(max !== undefined ? { max } : {}),
      ...withDefault((v): v is number => typeof v === 'number'),
    };
  }
  if (p.type === 'boolean') return { ...base, kind: 'boolean', ...withDefault((v): v is boolean => typeof v === 'boolean') };
  if (p.type === 'string') return { ...base, kind: 'string', ...withDefault((v): v is string => typeof v === 'string') };
  return { ...base, kind: 'json', ...('default' in p ? { default: p.default } : {}) };
}

/** The fields of an object schema; null when it is not an object schema or cannot be converted. */
export function schemaFields(schema: z.ZodType): FieldSpec[] | null {
  let json: unknown;
  try {
    json = z.toJSONSchema(schema, { io: 'input', unrepresentable: 'any' });
  } catch {
    return null;
  }
  if (!isObject(json) || json.type !== 'object' || !isObject(json.properties)) return null;
  const props = json.properties;
  return Object.keys(props).map((name) => fieldOf(name, isObject(props[name]) ? props[name] : {}));
}

/** A field's value as its text field shows it ('' for none). */
export function fieldText(field: FieldSpec, value: unknown): string {
  if (value === undefined) return '';
  if (field.kind === 'json') return JSON.stringify(value);
  return String(value);
}

/** A field's text read back: the value (undefined: cleared, the default applies) or why not. */
export function readField(field: FieldSpec, text: string): { ok: true; value: unknown } | { ok: false; reason: string } {
  const t = text.trim();
  if (t === '') return { ok: true, value: undefined };
  switch (field.kind) {
    case 'number':
    case 'integer': {
      const v = Number(t);
      if (!Number.isFinite(v)) return { ok: false, reason: 'a number' };
      if (field.kind === 'integer' && !Number.isInteger(v)) return { ok: false, reason: 'a whole number' };
      if (field.min !== undefined && v < field.min) return { ok: false, reason: `at least ${field.min}` };
      if (field.max !== undefined && v > field.max) return { ok: false, reason: `at most ${field.max}` };
      return { ok: true, value: v };
    }
    case 'boolean': return t === 'true' || t === 'false' ? { ok: true, value: t === 'true' } : { ok: false, reason: 'true or false' };
    case 'enum': return field.options.includes(t) ? { ok: true, value: t } : { ok: false, reason: `one of ${field.options.join(', ')}` };
    case 'string': return { ok: true, value: text };
    case 'json':
      try {
        return { ok: true, value: JSON.parse(t) };
      } catch {
        return { ok: false, reason: 'JSON' };
      }
  }
}

/** The params with one field set (undefined removes it); an empty result is undefined (no params). */
export function withField(params: Readonly<Record<string, unknown>> | undefined, name: string, value: unknown): Record<string, unknown> | undefined {
  const next = Object.fromEntries(Object.entries(params ?? {}).filter(([k]) => k !== name));
  if (value !== undefined) next[name] = value;
  return Object.keys(next).length === 0 ? undefined : next;
}
