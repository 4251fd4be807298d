/**
 * The inspector of an event: its tree, priority, what it does when a participant is busy,
 * the actor of each role and its argument values (the event edits of src/editor/behavior,
 * put under `['events', i]`), and a button that starts it in the running scene now.
 */
import type { ArgJson } from '../../behavior/tree/index.ts';
import {
  eventArgRows, eventRoles, formatPortInput, parsePortInput, setEventArg, setEventOnBusy, setEventPriority, setRoleActor, treeParams,
  type EditResult, type EventDocument, type TreeDocument,
} from '../behavior/index.ts';
import { CommitInput, readNumber } from './commit-input.tsx';
import { indexById, prefixChanges } from './doc-edits.ts';
import { useApp, useDoc } from './session-context.ts';

/** The event inspector. */
export function EventInspector({ id }: { readonly id: string }) {
  const { session } = useApp();
  const doc = useDoc((s) => s.doc);
  const index = indexById(doc.events, id);
  const event = doc.events[index] as EventDocument | undefined;
  if (event === undefined) return null;
  const tree = doc.trees.find((t) => t.id === event.tree) as TreeDocument | undefined;
  const params = tree === undefined ? {} : treeParams(tree);
  const edit = (r: EditResult): string | null => {
    if (!r.ok) return r.reason.endsWith('unchanged') ? null : r.reason;
    session.apply({ label: r.label, changes: prefixChanges(['events', index], r.changes) });
    return null;
  };
  const start = (): void => {
    const r = session.runner.startEvent(id);
    if (!r.ok) session.notices.getState().push('error', `Could not start ${id}: ${r.message}`);
  };
  return (
    <div className="ed-inspector-body" data-testid="insp-event">
      <h3>{event.id}<small>event of {event.tree}</small></h3>
      <button type="button" data-testid="insp-event-start" onClick={start}>Start now</button>
      <label className="ed-row">
        <span className="ed-row-label">priority<small>1..1000</small></span>
        <CommitInput testId="insp-event-priority" label="priority" value={String(event.priority ?? 1)}
          onCommit={(t) => { const r = readNumber(t); return r.ok ? edit(setEventPriority(event, r.value)) : r.reason; }} />
      </label>
      <label className="ed-row">
        <span className="ed-row-label">on busy</span>
        <select data-testid="insp-event-onbusy" value={event.onBusy ?? 'wait'} onChange={(e) => edit(setEventOnBusy(event, e.target.value as 'wait' | 'fail'))}>
          <option value="wait">wait</option><option value="fail">fail</option>
        </select>
      </label>
      <h4>roles</h4>
      {eventRoles(event, tree).map((r) => (
        <label key={r.param} className="ed-row" title={r.text}>
          <span className="ed-row-label">{r.param}<small>{r.source}</small></span>
          <CommitInput testId={`insp-event-role-${r.param}`} label={`actor of ${r.param}`} value={r.source === 'binding' ? r.actor ?? '' : ''}
            placeholder={r.text} disabled={r.source === 'query'} onCommit={(t) => edit(setRoleActor(event, r.param, t.trim()))} />
        </label>
      ))}
      <h4>arguments</h4>
      {eventArgRows(event, tree).map((a) => (
        <label key={a.param} className="ed-row">
          <span className="ed-row-label">{a.param}<small>{a.type}</small></span>
          <CommitInput testId={`insp-event-arg-${a.param}`} label={a.param} placeholder={a.text || '(none)'}
            value={a.isGiven ? formatPortInput((event.args as { [k: string]: ArgJson } | undefined)?.[a.param]) : ''}
            onCommit={(t) => {
              const read = parsePortInput(t, params[a.param]?.type);
              return read.ok ? edit(setEventArg(event, a.param, read.value)) : read.reason;
            }} />
        </label>
      ))}
    </div>
  );
}
