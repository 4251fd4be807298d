/**
 * The drawn pose graph node, one component for every node type: a header with the node's
 * id (double-click to rename) and its solo and mute toggles, its kind and type, and one
 * row per handle, each handle titled and classed by what flows through it. A node with
 * diagnostics gets a red (error) or amber (warning) border and their messages as tooltip.
 */
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { memo, useState, type FormEvent, type KeyboardEvent } from 'react';
import { usePoseGraphActions } from './editor-actions.ts';
import type { PoseFlowNode } from './flow-types.ts';
import type { HandleSpec } from './node-ports.ts';

function nodeClass(data: PoseFlowNode['data'], selected: boolean): string {
  const classes = ['pg-node', `pg-node--${data.role}`];
  if (data.severity !== null) classes.push(`pg-node--${data.severity}`);
  if (data.muted) classes.push('pg-node--muted');
  if (data.solo) classes.push('pg-node--solo');
  if (selected) classes.push('pg-node--selected');
  return classes.join(' ');
}

function PortRow({ nodeId, handle, side }: { nodeId: string; handle: HandleSpec; side: 'in' | 'out' }) {
  return (
    <div className={`pg-port pg-port--${side}`} title={handle.title}>
      <Handle
        type={side === 'in' ? 'target' : 'source'}
        position={side === 'in' ? Position.Left : Position.Right}
        id={handle.id}
        className={handle.className}
        title={handle.title}
        data-testid={`pg-handle-${nodeId}-${handle.id}`}
      />
      <span className="pg-port-label">{handle.connected || side === 'out' ? handle.id : `${handle.id} +`}</span>
    </div>
  );
}

function RenameField({ id, onDone }: { id: string; onDone: () => void }) {
  const actions = usePoseGraphActions();
  const [draft, setDraft] = useState(id);
  const [error, setError] = useState<string | null>(null);
  const submit = (event: FormEvent): void => {
    event.preventDefault();
    const why = actions.rename(id, draft);
    if (why === null) onDone();
    else setError(why);
  };
  const onKeyDown = (event: KeyboardEvent): void => {
    if (event.key === 'Escape') onDone();
  };
  return (
    <form className="pg-rename nodrag" onSubmit={submit}>
      <input
        className="pg-rename-input"
        data-testid={`pg-node-rename-${id}`}
        value={draft}
        autoFocus
        onChange={(e) => setDraft(e.target.value)}
        onKeyDown={onKeyDown}
        onBlur={onDone}
      />
      {error !== null && <span className="pg-rename-error" data-testid={`pg-node-rename-error-${id}`}>{error}</span>}
    </form>
  );
}

/** A pose graph node (React Flow custom node for every node type). */
export const PoseNode = memo(function PoseNode({ data, selected }: NodeProps<PoseFlowNode>) {
  const actions = usePoseGraphActions();
  const [renaming, setRenaming] = useState(false);
  const id = data.def.id;
  const tooltip = data.messages.length > 0 ? data.messages.join('\n') : undefined;
  const rows = Math.max(data.inputs.length, data.outputs.length);
  return (
    <div className={nodeClass(data, selected)} data-testid={`pg-node-${id}`} title={tooltip}>
      <div className="pg-node-header">
        {renaming ? (
          <RenameField id={id} onDone={() => setRenaming(false)} />
        ) : (
          <span className="pg-node-title" data-testid={`pg-node-title-${id}`} onDoubleClick={() => setRenaming(true)} title="Double-click to rename">
            {id}
          </span>
        )}
        {data.role !== 'output' && (
          <span className="pg-node-flags nodrag">
            <button
              type="button"
              className={`pg-flag pg-flag--solo${data.solo ? ' pg-flag--on' : ''}`}
              data-testid={`pg-node-solo-${id}`}
              aria-pressed={data.solo}
              title="Solo: only this node's path to the output, at full weight"
              onClick={() => actions.toggleFlag(id, 'solo')}
            >S</button>
            <button
              type="button"
              className={`pg-flag pg-flag--mute${data.muted ? ' pg-flag--on' : ''}`}
              data-testid={`pg-node-mute-${id}`}
              aria-pressed={data.muted}
              title="Mute: take this node's contribution out"
              onClick={() => actions.toggleFlag(id, 'mute')}
            >M</button>
          </span>
        )}
      </div>
      <div className="pg-node-subtitle">{data.subtitle}</div>
      <div className="pg-node-ports" style={{ gridTemplateRows: `repeat(${rows}, auto)` }}>
        <div className="pg-node-inputs">
          {data.inputs.map((h) => <PortRow key={h.id} nodeId={id} handle={h} side="in" />)}
        </div>
        <div className="pg-node-outputs">
          {data.outputs.map((h) => <PortRow key={h.id} nodeId={id} handle={h} side="out" />)}
        </div>
      </div>
      {data.messages.length > 0 && (
        <div className="pg-node-problems" data-testid={`pg-node-problems-${id}`}>
          {data.messages.length === 1 ? '1 problem' : `${data.messages.length} problems`}
        </div>
      )}
    </div>
  );
});
