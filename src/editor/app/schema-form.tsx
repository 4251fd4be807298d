/**
 * `<SchemaForm fields params onChange testId>`: a pose graph node's params edited against its
 * type's schema (schema-fields.ts): a select for yes/no and enums, a commit-on-enter text
 * field for the rest, each showing the schema's default as its placeholder. An emptied field
 * removes the key, so the default applies again.
 */
import { CommitInput } from './commit-input.tsx';
import { fieldText, readField, withField, type FieldSpec } from './schema-fields.ts';

/** Props of {@link SchemaForm}. */
export interface SchemaFormProps {
  readonly fields: readonly FieldSpec[];
  readonly params: Readonly<Record<string, unknown>> | undefined;
  /** The params after one field changed (undefined: none left). */
  readonly onChange: (params: Record<string, unknown> | undefined, field: string) => void;
  /** Prefix of the fields' test ids (`<testId>-<field>`). */
  readonly testId: string;
}

/** The generic params form. */
export function SchemaForm({ fields, params, onChange, testId }: SchemaFormProps) {
  return (
    <div className="ed-schema-form" data-testid={testId}>
      {fields.map((f) => {
        const value = params?.[f.name];
        const id = `${testId}-${f.name}`;
        const placeholder = f.default === undefined ? '' : fieldText(f, f.default);
        const set = (v: unknown): void => onChange(withField(params, f.name, v), f.name);
        return (
          <label key={f.name} className="ed-row" title={f.description}>
            <span className="ed-row-label">{f.name}</span>
            {f.kind === 'boolean' || f.kind === 'enum'
              ? (
                <select data-testid={id} value={value === undefined ? '' : String(value)}
                  onChange={(e) => { const r = readField(f, e.target.value); if (r.ok) set(r.value); }}>
                  <option value="">{`default (${placeholder || 'none'})`}</option>
                  {(f.kind === 'boolean' ? ['true', 'false'] : f.options).map((o) => <option key={o} value={o}>{o}</option>)}
                </select>
              )
              : (
                <CommitInput testId={id} label={f.name} value={fieldText(f, value)} placeholder={placeholder}
                  onCommit={(t) => { const r = readField(f, t); if (!r.ok) return r.reason; set(r.value); return null; }} />
              )}
          </label>
        );
      })}
    </div>
  );
}
