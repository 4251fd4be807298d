/**
 * The recovery offer: when the previous session left unsaved edits (autosave's `recover()`),
 * a banner says what and when, with Recover (open them) and Discard (keep what is open).
 */
import { useStore } from 'zustand';
import { useApp } from './session-context.ts';

/** The recovery banner (nothing when there is nothing to recover). */
export function RecoveryBanner() {
  const { session } = useApp();
  const offer = useStore(session.recovery, (s) => s.offer);
  if (offer === null) return null;
  const when = new Date(offer.savedAtMs).toLocaleString();
  return (
    <section className="ed-recovery" data-testid="recovery" role="alertdialog" aria-label="Recover unsaved edits">
      <span data-testid="recovery-text">Unsaved edits to {offer.name} from {when} (last: {offer.label}). Recover them?</span>
      <button type="button" data-testid="recovery-recover" onClick={() => session.recover()}>Recover</button>
      <button type="button" data-testid="recovery-discard" onClick={() => session.discardRecovery()}>Discard</button>
    </section>
  );
}
