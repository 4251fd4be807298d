/**
 * A text field that edits on Enter or when it loses focus (not on every key), shows `value`
 * while not being edited, and shows why a text was refused under it. Escape drops the draft.
 */
import { useState } from 'react';

/** Props of {@link CommitInput}. */
export interface CommitInputProps {
  readonly value: string;
  /** Called with the typed text; returns why it was refused, or null when it was taken. */
  readonly onCommit: (text: string) => string | null;
  readonly testId: string;
  readonly label: string;
  readonly placeholder?: string;
  readonly disabled?: boolean;
}

/** A commit-on-enter text field. */
export function CommitInput({ value, onCommit, testId, label, placeholder, disabled = false }: CommitInputProps) {
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const commit = (): void => {
    if (draft === null) return;
    const why = draft === value ? null : onCommit(draft);
    setError(why);
    if (why === null) setDraft(null);
  };
  return (
    <span className="ed-field">
      <input
        data-testid={testId} aria-label={label} value={draft ?? value} placeholder={placeholder} disabled={disabled}
        className={error !== null ? 'ed-field-refused' : undefined}
        onChange={(e) => setDraft(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key === 'Enter') commit();
          if (e.key === 'Escape') { setDraft(null); setError(null); }
        }}
      />
      {error !== null && <span className="ed-field-error" data-testid={`${testId}-error`}>{error}</span>}
    </span>
  );
}

/** Reads a finite number from a field's text, or says why not. */
export function readNumber(text: string): { ok: true; value: number } | { ok: false; reason: string } {
  const t = text.trim();
  const v = Number(t);
  return t !== '' && Number.isFinite(v) ? { ok: true, value: v } : { ok: false, reason: 'a number' };
}
