/** The behavior editor's commit-on-enter field: the shared one (src/editor/ui) in its classes. */
import type { ReactElement } from 'react';
import { CommitField as SharedCommitField, type CommitFieldProps } from '../ui/commit-field.tsx';

/** A commit-on-enter text field in the behavior editor's style (`bt-field`). */
export function CommitField(props: Omit<CommitFieldProps, 'classBase'>): ReactElement {
  return <SharedCommitField {...props} classBase="bt-field" />;
}
