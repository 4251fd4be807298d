/**
 * The app's commit-on-enter field (src/editor/ui/commit-field.tsx with the app's classes),
 * and reading a number from a field's text.
 */
import type { ReactElement } from 'react';
import { CommitField } from '../ui/commit-field.tsx';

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

/** A commit-on-enter text field in the app's style. */
export function CommitInput(props: CommitInputProps): ReactElement {
  return <CommitField {...props} classBase="ed-field" />;
}

/** Reads a finite number from a field's text, or says why not. */
export function readNumber(text: string): { ok: true; value: number } | { ok: false; reason: string } {
  const t = text.trim();
  const v = Number(t);
  return t !== '' && Number.isFinite(v) ? { ok: true, value: v } : { ok: false, reason: 'a number' };
}
