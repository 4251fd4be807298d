/**
 * The canvas's node components: a tree node (title, type, key arguments, diagnostics on the
 * node and on the argument they name, status colour, buttons to move it among its siblings
 * or delete it), the tree header (id, description, parameters) and the event header (id,
 * priority, policy, one row per role, argument values). `behaviorNodeTypes` is built once
 * at module scope, as React Flow wants.
 */
import { Handle, Position, type NodeProps, type NodeTypes } from '@xyflow/react';
import type { MouseEvent, ReactElement } from 'react';
import { useBehaviorEditorActions } from './editor-context.ts';
import type { EventHeaderNode, TreeFlowNode, TreeHeaderNode } from './flow-types.ts';
import { worstSeverity, type NodeDiagnostic } from './node-diagnostics.ts';

function DiagnosticLine({ list, testId }: { list: readonly NodeDiagnostic[]; testId: string }): ReactElement | null {
  if (list.length === 0) return null;
  const worst = worstSeverity(list) ?? 'info';
  return (
    <div className={`bt-node-diag bt-diag-text-${worst}`} data-testid={testId} title={list.map((d) => `${d.code}: ${d.message}`).join('\n')}>
      {list[0].message}{list.length > 1 ? ` (+${list.length - 1})` : ''}
    </div>
  );
}

function stop(fn: () => void): (e: MouseEvent) => void {
  return (e) => {
    e.stopPropagation();
    fn();
  };
}

/** A tree node. */
export function TreeNodeView({ id, data, selected }: NodeProps<TreeFlowNode>): ReactElement {
  const actions = useBehaviorEditorActions();
  const { summary, diagnostics } = data;
  const worst = worstSeverity(diagnostics);
  const badPorts = new Set(diagnostics.map((d) => d.port).filter((p): p is string => p !== undefined));
  const cls = ['bt-node', `bt-cat-${summary.category}`, worst !== null ? `bt-diag-${worst}` : '', selected === true ? 'bt-selected' : ''].join(' ');
  return (
    <div className={cls} data-testid={`bt-node-${id}`} data-status={data.status ?? 'none'} title={diagnostics.map((d) => d.message).join('\n') || undefined}>
      <Handle type="target" position={Position.Top} isConnectable={!actions.readOnly && id !== 'root'} />
      <div className="bt-node-head">
        <span className="bt-node-title">{summary.title}</span>
        <span className="bt-node-type">{summary.title !== summary.type ? summary.type : summary.category}</span>
      </div>
      {summary.rows.length > 0 && (
        <ul className="bt-node-ports">
          {summary.rows.map((r) => (
            <li key={r.port} className={`bt-port${r.isParam ? ' bt-port-param' : ''}${r.isMissing ? ' bt-port-missing' : ''}${badPorts.has(r.port) ? ' bt-port-bad' : ''}`}>
              <span className="bt-port-name">{r.port}</span>
              <span className="bt-port-value">{r.isMissing ? 'missing' : r.text}</span>
            </li>
          ))}
        </ul>
      )}
      <DiagnosticLine list={diagnostics} testId={`bt-node-diag-${id}`} />
      {!actions.readOnly && id !== 'root' && (
        <div className="bt-node-tools nodrag">
          <button type="button" data-testid={`bt-node-left-${id}`} title="Move left (earlier among its siblings)" disabled={data.isFirstChild} onClick={stop(() => actions.shift(id, -1))}>◀</button>
          <button type="button" data-testid={`bt-node-right-${id}`} title="Move right (later among its siblings)" disabled={data.isLastChild} onClick={stop(() => actions.shift(id, 1))}>▶</button>
          <button type="button" data-testid={`bt-node-delete-${id}`} title="Delete this node and its subtree" onClick={stop(() => actions.remove(id))}>✕</button>
        </div>
      )}
      {summary.category !== 'leaf' && <Handle type="source" position={Position.Bottom} isConnectable={!actions.readOnly} />}
    </div>
  );
}

/** The header of a tree view: its id, description and parameters. */
export function TreeHeaderView({ data, selected }: NodeProps<TreeHeaderNode>): ReactElement {
  const { meta, params, diagnostics } = data;
  const bad = new Set(diagnostics.filter((d) => d.field[0] === 'params').map((d) => String(d.field[1])));
  return (
    <div className={`bt-header${selected === true ? ' bt-selected' : ''}`} data-testid="bt-tree-header">
      <div className="bt-header-title">{meta.id}<span className="bt-header-kind">tree</span></div>
      {meta.description !== undefined && <div className="bt-header-description">{meta.description}</div>}
      <ul className="bt-header-rows">
        {params.map((p) => (
          <li key={p.name} className={bad.has(p.name) ? 'bt-row-bad' : ''} data-testid={`bt-param-row-${p.name}`} title={p.description}>
            <span className="bt-row-name">${p.name}</span>
            <span className="bt-row-type">{p.type}</span>
            <span className="bt-row-value">{p.defaultText}</span>
          </li>
        ))}
      </ul>
      <DiagnosticLine list={diagnostics} testId="bt-tree-header-diag" />
      <Handle type="source" position={Position.Bottom} isConnectable={false} />
    </div>
  );
}

/** The header of an event view: priority and policy, one row per role, then the argument values. */
export function EventHeaderView({ data, selected }: NodeProps<EventHeaderNode>): ReactElement {
  const { event, roles, args, diagnostics, treeMeta } = data;
  const badArgs = new Set(diagnostics.map((d) => d.port).filter((p): p is string => p !== undefined));
  return (
    <div className={`bt-header bt-event-header${selected === true ? ' bt-selected' : ''}`} data-testid="bt-event-header">
      <div className="bt-header-title">{event.id}<span className="bt-header-kind">event</span></div>
      <div className="bt-header-policy" data-testid="bt-event-policy">
        priority {event.priority ?? 1} · on busy {event.onBusy ?? 'wait'}{(event.onBusy ?? 'wait') === 'wait' ? ` ≤ ${event.maxWait ?? 5} s` : ''} · tree {event.tree}{treeMeta === null ? ' (missing)' : ''}
      </div>
      <ul className="bt-header-rows">
        {roles.map((r) => (
          <li key={r.param} className={`bt-role bt-role-${r.source}`} data-testid={`bt-role-${r.param}`}>
            <span className="bt-row-name">{r.param}</span>
            <span className="bt-row-value">{r.text}</span>
          </li>
        ))}
        {args.map((a) => (
          <li key={a.param} className={`bt-arg${a.isMissing ? ' bt-row-missing' : ''}${a.isUnknown || badArgs.has(a.param) ? ' bt-row-bad' : ''}`} data-testid={`bt-event-arg-${a.param}`}>
            <span className="bt-row-name">${a.param}</span>
            <span className="bt-row-type">{a.type}</span>
            <span className="bt-row-value">{a.isMissing ? 'missing' : a.text}</span>
          </li>
        ))}
      </ul>
      <DiagnosticLine list={diagnostics} testId="bt-event-header-diag" />
      {treeMeta !== null && <Handle type="source" position={Position.Bottom} isConnectable={false} />}
    </div>
  );
}

/** The node types of the behavior canvas, built once. */
export const behaviorNodeTypes: NodeTypes = {
  behaviorNode: TreeNodeView,
  treeHeader: TreeHeaderView,
  eventHeader: EventHeaderView,
};
