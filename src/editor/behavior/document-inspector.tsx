/**
 * The inspector of the document itself. `<TreeInspector>`: the tree's description and its
 * parameters (rename, retype, default, description, remove, add). `<EventInspector>`: an
 * event's priority and wait policy, the actor of each role and the values it gives its
 * tree's other parameters. Every commit is an edit result handed to `onEdit`.
 */
import { useState, type ReactElement } from 'react';
import type { ArgJson, ParamType, TreeParamDef } from '../../behavior/tree/index.ts';
import { CommitField } from './behavior-field.tsx';
import { eventArgRows, eventRoles } from './event-roles.ts';
import {
  setEventArg, setEventMaxWait, setEventOnBusy, setEventPriority, setEventWhileSitting, setRoleActor,
} from './event-edits.ts';
import { PARAM_TYPES, removeTreeParam, renameTreeParam, retypeParam, setTreeDescription, setTreeParam } from './params-edits.ts';
import { formatPortInput, parsePortInput } from './port-input.ts';
import { treeParams, type EventDocument, type TreeDocument } from './tree-document.ts';
import type { EditResult } from './tree-edits.ts';

type OnEdit = (result: EditResult) => string | null;

function TypeChoice({ value, onType, testId, disabled }: { value: ParamType; onType: (t: ParamType) => void; testId: string; disabled: boolean }): ReactElement {
  return (
    <select data-testid={testId} value={value} disabled={disabled} onChange={(e) => onType(e.target.value as ParamType)}>
      {PARAM_TYPES.map((t) => <option key={t} value={t}>{t}</option>)}
    </select>
  );
}

export interface TreeInspectorProps {
  readonly tree: TreeDocument;
  readonly readOnly: boolean;
  readonly onEdit: OnEdit;
}

/** The tree's description and parameters. */
export function TreeInspector({ tree, readOnly, onEdit }: TreeInspectorProps): ReactElement {
  const [newName, setNewName] = useState('');
  const [newType, setNewType] = useState<ParamType>('string');
  const params = treeParams(tree);
  const withDefault = (name: string, def: TreeParamDef, text: string): string | null => {
    const read = parsePortInput(text, def.type);
    if (!read.ok) return read.reason;
    const { default: _old, ...rest } = def;
    return onEdit(setTreeParam(tree, name, (read.value === undefined ? rest : { ...rest, default: read.value }) as TreeParamDef));
  };
  return (
    <div className="bt-inspector" data-testid="bt-tree-inspector">
      <h4>{tree.id}<span className="bt-inspector-category">tree</span></h4>
      <label className="bt-inspector-row">
        <span>description</span>
        <CommitField testId="bt-tree-description" value={tree.description ?? ''} disabled={readOnly} onCommit={(t) => onEdit(setTreeDescription(tree, t))} />
      </label>
      <h5>parameters</h5>
      {Object.entries(params).map(([name, def]) => (
        <div key={name} className="bt-param-edit" data-testid={`bt-param-${name}`}>
          <CommitField testId={`bt-param-name-${name}`} label="name" value={name} disabled={readOnly} onCommit={(t) => onEdit(renameTreeParam(tree, name, t.trim()))} />
          <TypeChoice testId={`bt-param-type-${name}`} value={def.type} disabled={readOnly} onType={(t) => { if (t !== def.type) onEdit(setTreeParam(tree, name, retypeParam(def, t))); }} />
          <CommitField testId={`bt-param-default-${name}`} label="default" value={formatPortInput(def.default)} placeholder="(no default)" disabled={readOnly} onCommit={(t) => withDefault(name, def, t)} />
          <button type="button" data-testid={`bt-param-remove-${name}`} disabled={readOnly} title="Remove this parameter" onClick={() => onEdit(removeTreeParam(tree, name))}>✕</button>
        </div>
      ))}
      {!readOnly && (
        <div className="bt-param-edit bt-param-new">
          <input data-testid="bt-param-new-name" placeholder="new parameter" value={newName} onChange={(e) => setNewName(e.target.value)} />
          <TypeChoice testId="bt-param-new-type" value={newType} disabled={false} onType={setNewType} />
          <button type="button" data-testid="bt-param-add" onClick={() => {
            if (onEdit(setTreeParam(tree, newName.trim(), { type: newType } as TreeParamDef)) === null) setNewName('');
          }}>Add</button>
        </div>
      )}
    </div>
  );
}

export interface EventInspectorProps {
  readonly event: EventDocument;
  readonly tree: TreeDocument | undefined;
  readonly readOnly: boolean;
  readonly onEdit: OnEdit;
}

/** An event's priority, policy, roles and argument values. */
export function EventInspector({ event, tree, readOnly, onEdit }: EventInspectorProps): ReactElement {
  const roles = eventRoles(event, tree);
  const args = eventArgRows(event, tree);
  const params = tree === undefined ? {} : treeParams(tree);
  const onBusy = event.onBusy ?? 'wait';
  return (
    <div className="bt-inspector" data-testid="bt-event-inspector">
      <h4>{event.id}<span className="bt-inspector-category">event of {event.tree}</span></h4>
      <label className="bt-inspector-row">
        <span>priority<small>1..1000</small></span>
        <CommitField testId="bt-event-priority" value={String(event.priority ?? 1)} disabled={readOnly}
          onCommit={(t) => (t.trim() === '' || !Number.isFinite(Number(t)) ? 'a whole number from 1 to 1000' : onEdit(setEventPriority(event, Number(t))))} />
      </label>
      <label className="bt-inspector-row">
        <span>on busy</span>
        <select data-testid="bt-event-onbusy" value={onBusy} disabled={readOnly} onChange={(e) => onEdit(setEventOnBusy(event, e.target.value as 'wait' | 'fail'))}>
          <option value="wait">wait</option><option value="fail">fail</option>
        </select>
      </label>
      <label className="bt-inspector-row">
        <span>max wait<small>s</small></span>
        <CommitField testId="bt-event-maxwait" value={String(event.maxWait ?? 5)} disabled={readOnly || onBusy === 'fail'}
          onCommit={(t) => (t.trim() === '' || !Number.isFinite(Number(t)) ? 'seconds, a number' : onEdit(setEventMaxWait(event, Number(t))))} />
      </label>
      <label className="bt-inspector-row">
        <span>while sitting</span>
        <select data-testid="bt-event-whilesitting" value={event.whileSitting ?? 'stand-first'} disabled={readOnly}
          onChange={(e) => onEdit(setEventWhileSitting(event, e.target.value as 'stand-first' | 'fail'))}>
          <option value="stand-first">stand first</option><option value="fail">fail</option>
        </select>
      </label>
      <h5>roles</h5>
      {roles.map((r) => (
        <label key={r.param} className="bt-inspector-row" title={r.text}>
          <span>{r.param}<small>{r.source}</small></span>
          <CommitField testId={`bt-role-actor-${r.param}`} label={`actor of ${r.param}`} value={r.source === 'binding' ? r.actor ?? '' : ''}
            placeholder={r.text} disabled={readOnly || r.source === 'query'} onCommit={(t) => onEdit(setRoleActor(event, r.param, t.trim()))} />
        </label>
      ))}
      <h5>arguments</h5>
      {args.map((a) => (
        <label key={a.param} className={`bt-inspector-row${a.isUnknown ? ' bt-row-bad' : ''}`}>
          <span>{a.param}<small>{a.type}</small></span>
          <CommitField testId={`bt-event-arg-value-${a.param}`} label={a.param} disabled={readOnly}
            value={a.isGiven ? formatPortInput((event.args as { [k: string]: ArgJson } | undefined)?.[a.param]) : ''} placeholder={a.text || '(none)'}
            onCommit={(t) => {
              const read = parsePortInput(t, params[a.param]?.type);
              if (!read.ok) return read.reason;
              return onEdit(setEventArg(event, a.param, read.value));
            }} />
        </label>
      ))}
    </div>
  );
}
