/** The generic params form: fields from a registered choreographer's schema, read back with its ranges. */
import { describe, expect, it } from 'vitest';
import { createStandardRegistry } from '../../../src/choreographers/index.ts';
import { readField, schemaFields, withField, type FieldSpec } from '../../../src/editor/app/schema-fields.ts';
import { z } from '../../../src/core/zod.ts';

const registry = createStandardRegistry();

describe('schema fields', () => {
  it('makes one field per param of a choreographer: enums, numbers with their ranges, whole numbers', () => {
    const fields = schemaFields(registry.choreographers.get('gesture')!.paramsSchema)!;
    const byName = new Map(fields.map((f) => [f.name, f]));
    expect(byName.get('policy')).toMatchObject({ kind: 'enum', options: ['queue', 'replace'], default: 'queue' });
    expect(byName.get('fadeIn')).toMatchObject({ kind: 'number', min: 0, max: 5, default: 0.3 });
    expect(byName.get('queueLength')).toMatchObject({ kind: 'integer' });
    const gaze = schemaFields(registry.choreographers.get('gaze')!.paramsSchema)!;
    expect(gaze.find((f) => f.name === 'chain')?.kind).toBe('json');
  });

  it('reads a field back or says why not, and an empty text clears it', () => {
    const fade: FieldSpec = { name: 'fadeIn', kind: 'number', min: 0, max: 5 };
    expect(readField(fade, '1.5')).toEqual({ ok: true, value: 1.5 });
    expect(readField(fade, '9')).toEqual({ ok: false, reason: 'at most 5' });
    expect(readField(fade, 'x')).toEqual({ ok: false, reason: 'a number' });
    expect(readField(fade, ' ')).toEqual({ ok: true, value: undefined });
    expect(readField({ name: 'n', kind: 'integer' }, '2.5')).toEqual({ ok: false, reason: 'a whole number' });
    expect(readField({ name: 'c', kind: 'json' }, '[1, 2]')).toEqual({ ok: true, value: [1, 2] });
    expect(readField({ name: 'p', kind: 'enum', options: ['a'] }, 'b').ok).toBe(false);
  });

  it('sets and removes one param, leaving no empty params object', () => {
    expect(withField({ a: 1 }, 'b', 2)).toEqual({ a: 1, b: 2 });
    expect(withField({ a: 1, b: 2 }, 'a', undefined)).toEqual({ b: 2 });
    expect(withField({ a: 1 }, 'a', undefined)).toBeUndefined();
  });

  it('has no form for a schema that is not an object', () => {
    expect(schemaFields(z.number())).toBeNull();
  });
});
