/**
 * A text field that edits a value on Enter or when it loses focus (not on every key), and
 * shows why a text was refused under it. While not being edited it shows `value`; Escape
 * drops the draft. Shared by the editor's inspectors (app) and the behavior editor.
 */
import { useState, type ReactElement } from 'react';

export interface CommitFieldProps {
  readonly value: string;
  /** Called with the typed text; returns why it was refused, or null when it was taken. */
  readonly onCommit: (text: string) => string | null;
  readonly testId: string;
  readonly placeholder?: string;
  /** The id of a datalist of suggestions. */
  readonly list?: string;
  readonly disabled?: boolean;
  readonly label?: string;
  /** The CSS class of the wrapper; the input gets `<base>-refused`, the message `<base>-error`. */
  readonly classBase: string;
}

/** A commit-on-enter text field. */
export function CommitField({ value, onCommit, testId, placeholder, list, disabled = false, label, classBase }: CommitFieldProps): ReactElement {
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const commit = (): void => {
    if (draft === null) return;
    const why = draft === value ? null : onCommit(draft);
    setError(why);
    if (why === null) setDraft(null);
  };
  return (
    <span className={classBase}>
      <input
        data-testid={testId} aria-label={label} value={draft ?? value} placeholder={placeholder} list={list} disabled={disabled}
        className={error !== null ? `${classBase}-refused` : undefined}
        onChange={(e) => setDraft(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key === 'Enter') commit();
          if (e.key === 'Escape') { setDraft(null); setError(null); }
        }}
      />
      {error !== null && <span className={`${classBase}-error`} data-testid={`${testId}-error`}>{error}</span>}
    </span>
  );
}
