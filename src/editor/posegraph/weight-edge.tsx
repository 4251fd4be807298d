/**
 * The drawn pose graph edge: a bezier path styled by what flows along it (a full pose, or a
 * shadow and its mask: dashed), and a label with its weight expression. Clicking the label
 * opens an inline editor that checks the expression against the graph's parameters as it
 * is typed; Enter commits a valid one, Escape or leaving the field discards it. An edge
 * with diagnostics is drawn red (amber for warnings) with their messages on its label.
 */
import { BaseEdge, EdgeLabelRenderer, getBezierPath, type EdgeProps } from '@xyflow/react';
import { memo, useState, type FormEvent, type KeyboardEvent } from 'react';
import { usePoseGraphActions } from './editor-actions.ts';
import type { PoseFlowEdge } from './flow-types.ts';
import { checkWeightText } from './weight-text.ts';

function WeightField({ id, index, initial, onDone }: { id: string; index: number; initial: string; onDone: () => void }) {
  const actions = usePoseGraphActions();
  const [draft, setDraft] = useState(initial);
  const [refusal, setRefusal] = useState<string | null>(null);
  const check = checkWeightText(draft, actions.params);
  const error = check.ok ? refusal : check.error;
  const submit = (event: FormEvent): void => {
    event.preventDefault();
    if (!check.ok) return;
    const why = actions.commitWeight(index, draft);
    if (why === null) onDone();
    else setRefusal(why);
  };
  const onKeyDown = (event: KeyboardEvent): void => {
    if (event.key === 'Escape') onDone();
  };
  return (
    <form className="pg-weight-form" onSubmit={submit}>
      <input
        className={`pg-weight-input${check.ok ? '' : ' pg-weight-input--invalid'}`}
        data-testid={`pg-edge-weight-input-${id}`}
        value={draft}
        placeholder="1"
        autoFocus
        aria-invalid={!check.ok}
        onChange={(e) => {
          setDraft(e.target.value);
          setRefusal(null);
        }}
        onKeyDown={onKeyDown}
        onBlur={onDone}
      />
      {error !== null && <span className="pg-weight-error" data-testid={`pg-edge-weight-error-${id}`}>{error}</span>}
    </form>
  );
}

/** A pose graph edge with its weight label (React Flow custom edge type `weighted`). */
export const WeightEdge = memo(function WeightEdge(props: EdgeProps<PoseFlowEdge>) {
  const { id, data, sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition, markerEnd, selected } = props;
  const [editing, setEditing] = useState(false);
  const [path, labelX, labelY] = getBezierPath({ sourceX, sourceY, sourcePosition, targetX, targetY, targetPosition });
  const flow = data?.flow ?? 'pose';
  const severity = data?.severity ?? null;
  const pathClass = `pg-edge-path pg-edge-path--${flow}${severity === null ? '' : ` pg-edge-path--${severity}`}${selected ? ' pg-edge-path--selected' : ''}`;
  const showLabel = data !== undefined && (data.intoBlend || data.weightText !== '' || data.messages.length > 0);
  const tooltip = data === undefined ? undefined : [
    data.intoBlend ? `weight: ${data.weightText || '1'} (click to edit)` : 'not into a blend: a weight here is ignored',
    ...data.messages,
  ].join('\n');
  return (
    <>
      <BaseEdge id={id} path={path} markerEnd={markerEnd} className={pathClass} />
      {showLabel && (
        <EdgeLabelRenderer>
          <div
            className={`pg-edge-label nodrag nopan${severity === null ? '' : ` pg-edge-label--${severity}`}`}
            style={{ position: 'absolute', transform: `translate(-50%, -50%) translate(${labelX}px, ${labelY}px)`, pointerEvents: 'all' }}
            data-testid={`pg-edge-label-${id}`}
            title={tooltip}
          >
            {editing ? (
              <WeightField id={id} index={data.index} initial={data.weightText} onDone={() => setEditing(false)} />
            ) : (
              <button type="button" className="pg-edge-weight" data-testid={`pg-edge-weight-${id}`} onClick={() => setEditing(true)}>
                {data.weightText === '' ? (data.intoBlend ? '1' : '!') : data.weightText}
              </button>
            )}
          </div>
        </EdgeLabelRenderer>
      )}
    </>
  );
});
