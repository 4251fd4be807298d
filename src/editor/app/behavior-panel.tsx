/**
 * The behavior tab: a list of the document's trees and events to pick one (and "new event"
 * for a tree), the behavior editor of src/editor/behavior on the picked one (its edits put
 * under `['trees', i]` or `['events', i]`), and the monitor of the running scene under it:
 * the nodes coloured by the scheduler's status log of the instance shown, each character's
 * state, the event instances and their statuses, a replay slider over the log, and a
 * button that starts the shown event now.
 */
import { useCallback, useMemo, useState } from 'react';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import {
  actorsAt, BehaviorEditor, diagnosticsUnder, eventsAt, instancesOfTree, statusAt, StatusTimeline,
  type BehaviorEditorDocument, type DocChange, type EditTarget, type EventDocument, type TreeDocument,
} from '../behavior/index.ts';
import { indexById, newEventTransaction, prefixChanges } from './doc-edits.ts';
import { useApp, useDoc, useUi } from './session-context.ts';
import type { BehaviorRef } from './ui-state.ts';
import { useMonitor } from './use-monitor.ts';

const NO_DIAGNOSTICS: readonly Diagnostic[] = [];

/** The list of trees and events, and the new-event control. */
function BehaviorList({ shown }: { readonly shown: BehaviorRef | null }) {
  const { session, ui } = useApp();
  const trees = useDoc((s) => s.doc.trees);
  const events = useDoc((s) => s.doc.events);
  const [treeForEvent, setTreeForEvent] = useState('');
  const pick = (ref: BehaviorRef): void => {
    ui.getState().showBehavior(ref);
    session.store.getState().select({ kind: ref.kind, id: ref.id });
  };
  const item = (ref: BehaviorRef) => {
    const on = shown !== null && shown.kind === ref.kind && shown.id === ref.id;
    return (
      <li key={`${ref.kind}:${ref.id}`}>
        <button type="button" className={on ? 'ed-outline-item ed-selected' : 'ed-outline-item'} aria-pressed={on}
          data-testid={`bt-list-${ref.kind}-${ref.id}`} onClick={() => pick(ref)}>{ref.id}</button>
      </li>
    );
  };
  const tree = treeForEvent !== '' ? treeForEvent : trees[0]?.id ?? '';
  return (
    <nav className="ed-bt-list" data-testid="bt-list">
      <h3>Events</h3>
      <ul>{events.map((e) => item({ kind: 'event', id: e.id }))}</ul>
      <div className="ed-new-event">
        <select data-testid="bt-new-event-tree" aria-label="Tree of the new event" value={tree} onChange={(e) => setTreeForEvent(e.target.value)}>
          {trees.map((t) => <option key={t.id} value={t.id}>{t.id}</option>)}
        </select>
        <button type="button" data-testid="bt-new-event" disabled={tree === ''} onClick={() => {
          const { tx, id } = newEventTransaction(session.store.getState().doc, tree);
          session.apply(tx);
          pick({ kind: 'event', id });
        }}>New event</button>
      </div>
      <h3>Trees</h3>
      <ul>{trees.map((t) => item({ kind: 'tree', id: t.id }))}</ul>
    </nav>
  );
}

/** The tree or event the tab shows: the chosen one if it still exists, else the first event, else the first tree. */
function shownRef(chosen: BehaviorRef | null, events: readonly { id: string }[], trees: readonly { id: string }[]): BehaviorRef | null {
  if (chosen !== null && indexById(chosen.kind === 'event' ? events : trees, chosen.id) >= 0) return chosen;
  if (events.length > 0) return { kind: 'event', id: events[0].id };
  return trees.length > 0 ? { kind: 'tree', id: trees[0].id } : null;
}

/** The behavior tab. */
export function BehaviorPanel() {
  const { session, ui } = useApp();
  const doc = useDoc((s) => s.doc);
  const diagnostics = useDoc((s) => s.diagnostics);
  const chosen = useUi((s) => s.behavior);
  const chosenInstance = useUi((s) => s.instance);
  const monitorTime = useUi((s) => s.monitorTime);
  const monitor = useMonitor(session.runner);
  const time = monitorTime ?? monitor.time;
  const ref = shownRef(chosen, doc.events, doc.trees);

  const eventIndex = ref?.kind === 'event' ? indexById(doc.events, ref.id) : -1;
  const event = eventIndex >= 0 ? doc.events[eventIndex] as EventDocument : undefined;
  const treeId = ref?.kind === 'tree' ? ref.id : event?.tree;
  const treeIndex = treeId === undefined ? -1 : indexById(doc.trees, treeId);
  const tree = treeIndex >= 0 ? doc.trees[treeIndex] as TreeDocument : undefined;
  const document = useMemo<BehaviorEditorDocument | null>(() => {
    if (event !== undefined) return { kind: 'event', event, ...(tree !== undefined ? { tree } : {}) };
    return tree !== undefined ? { kind: 'tree', tree } : null;
  }, [event, tree]);
  const treeDiagnostics = useMemo(() => (treeIndex < 0 ? NO_DIAGNOSTICS : diagnosticsUnder(diagnostics, ['trees', treeIndex])), [diagnostics, treeIndex]);
  const eventDiagnostics = useMemo(() => (eventIndex < 0 ? NO_DIAGNOSTICS : diagnosticsUnder(diagnostics, ['events', eventIndex])), [diagnostics, eventIndex]);

  // the instance the canvas is coloured by: the event's latest, or the tree's chosen (else first) one
  const eventTree = useCallback((def: string): string | undefined =>
    doc.events.find((e) => e.id === def)?.tree ?? doc.triggers.find((t) => t.event.id === def)?.event.tree, [doc.events, doc.triggers]);
  const events = useMemo(() => eventsAt(monitor.log, time), [monitor.log, time]);
  const instance = useMemo(() => {
    if (event !== undefined) return events.filter((e) => e.id.startsWith(`${event.id}#`)).at(-1)?.id ?? null;
    if (tree === undefined) return null;
    const all = instancesOfTree(monitor.log, tree.id, eventTree).map((i) => i.instance);
    return chosenInstance !== null && all.includes(chosenInstance) ? chosenInstance : all[0] ?? null;
  }, [event, tree, events, monitor.log, eventTree, chosenInstance]);
  const statuses = useMemo(() => (instance === null ? undefined : statusAt(monitor.log, time)[instance]), [monitor.log, time, instance]);
  const actors = useMemo(() => actorsAt(monitor.log, time), [monitor.log, time]);

  const onChange = useCallback((changes: DocChange[], label: string, target: EditTarget): void => {
    const prefix = target === 'event' ? ['events', eventIndex] : ['trees', treeIndex];
    if ((prefix[1] as number) < 0) return;
    session.apply({ label, changes: prefixChanges(prefix, changes) });
  }, [session, eventIndex, treeIndex]);
  const onPickInstance = useCallback((picked: string): void => {
    const hash = picked.lastIndexOf('#');
    const u = ui.getState();
    if (hash > 0 && doc.events.some((e) => e.id === picked.slice(0, hash))) u.showBehavior({ kind: 'event', id: picked.slice(0, hash) });
    else if (hash < 0) {
      const t = picked.slice(picked.indexOf('/') + 1);
      if (doc.trees.some((x) => x.id === t)) { u.showBehavior({ kind: 'tree', id: t }); u.setInstance(picked); }
    }
  }, [ui, doc.events, doc.trees]);
  const start = (): void => {
    if (event === undefined) return;
    const r = session.runner.startEvent(event.id);
    if (!r.ok) session.notices.getState().push('error', `Could not start ${event.id}: ${r.message}`);
    else ui.getState().setMonitorTime(null);
  };

  return (
    <div className="ed-behavior" data-testid="bt-panel">
      <BehaviorList shown={ref} />
      <div className="ed-behavior-main">
        {document === null
          ? <p className="ed-note" data-testid="bt-panel-empty">The scene has no trees or events yet.</p>
          : (
            <BehaviorEditor key={`${ref?.kind}:${ref?.id}`} document={document} registry={session.env.validation.nodes}
              diagnostics={treeDiagnostics} eventDiagnostics={eventDiagnostics} statuses={statuses} actors={actors}
              onChange={onChange} onPickInstance={onPickInstance} />
          )}
        <div className="ed-monitor" data-testid="monitor">
          {event !== undefined && <button type="button" data-testid="bt-start-event" onClick={start}>Start {event.id} now</button>}
          <span className="ed-monitor-instance" data-testid="monitor-instance">{instance ?? 'not running'}</span>
          <StatusTimeline log={monitor.log} time={time} onTime={(t) => ui.getState().setMonitorTime(t)} {...(instance !== null ? { instance } : {})} />
          <button type="button" data-testid="monitor-live" disabled={monitorTime === null} onClick={() => ui.getState().setMonitorTime(null)}>Live</button>
          <ul className="ed-monitor-events" data-testid="monitor-events">
            {events.slice(-6).map((e) => (
              <li key={e.id} data-testid={`monitor-event-${e.id}`} data-status={e.status} className={`ed-status-${e.status}`}>
                {e.id} {e.status}{e.reason !== undefined ? ` (${e.reason})` : ''}
              </li>
            ))}
          </ul>
        </div>
      </div>
    </div>
  );
}
