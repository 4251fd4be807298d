/**
 * The notices under the top bar (notices.ts): each says what happened and lists its
 * diagnostics with their JSON paths and codes; each can be dismissed.
 */
import { useStore } from 'zustand';
import { jsonPath } from '../../core/diagnostics/index.ts';
import { useApp } from './session-context.ts';

/** The notices panel (nothing when there are none). */
export function NoticesPanel() {
  const { session } = useApp();
  const notices = useStore(session.notices, (s) => s.notices);
  if (notices.length === 0) return null;
  return (
    <section className="ed-notices" data-testid="notices" aria-live="polite">
      {notices.map((n) => (
        <div key={n.id} className={`ed-notice ed-tone-${n.tone}`} data-testid="notice" data-tone={n.tone}>
          <div className="ed-notice-title">
            <span data-testid="notice-title">{n.title}</span>
            <button type="button" data-testid="notice-dismiss" aria-label="Dismiss" onClick={() => session.notices.getState().dismiss(n.id)}>×</button>
          </div>
          {n.diagnostics.length > 0 && (
            <ul>
              {n.diagnostics.map((d, i) => (
                <li key={i} data-testid="notice-diagnostic">{jsonPath(d.path)}: {d.message} ({d.code})</li>
              ))}
            </ul>
          )}
        </div>
      ))}
    </section>
  );
}
