/**
 * `<StatusTimeline log time onTime>`: replays a status log with a time slider (one step per
 * behavior tick), buttons to jump to the start, the previous change, the next change and
 * the end, the time in seconds, and a marker per event transition along the track (click
 * one to jump there). Props in, callbacks out.
 */
import { useMemo, type ReactElement } from 'react';
import type { SchedulerLogEntry } from '../../behavior/scheduler/index.ts';
import { changeTimes, logSpan } from './status-log.ts';
import { nextChange, previousChange, timelineMarkers, TIMELINE_STEP } from './timeline-model.ts';
import './behavior-editor.css';

export interface StatusTimelineProps {
  readonly log: readonly SchedulerLogEntry[];
  /** The time shown, simulated seconds. */
  readonly time: number;
  readonly onTime: (time: number) => void;
  /** Step between the changes of this tree instance only (default: any change). */
  readonly instance?: string;
}

/** The time slider of the monitor. */
export function StatusTimeline({ log, time, onTime, instance }: StatusTimelineProps): ReactElement {
  const span = useMemo(() => logSpan(log), [log]);
  const times = useMemo(() => changeTimes(log, instance), [log, instance]);
  const markers = useMemo(() => timelineMarkers(log, span), [log, span]);
  const jump = (t: number | null): void => {
    if (t !== null) onTime(t);
  };
  const empty = log.length === 0;
  return (
    <div className="bt-timeline" data-testid="bt-timeline">
      <button type="button" data-testid="bt-timeline-start" title="Start" disabled={empty} onClick={() => onTime(span.start)}>«</button>
      <button type="button" data-testid="bt-timeline-prev" title="Previous change" disabled={empty} onClick={() => jump(previousChange(times, time))}>◀</button>
      <div className="bt-timeline-track">
        <input
          type="range" data-testid="bt-timeline-slider" aria-label="Simulated time"
          min={span.start} max={span.end} step={TIMELINE_STEP} value={Math.max(span.start, Math.min(span.end, time))} disabled={empty}
          onChange={(e) => onTime(Number(e.target.value))}
        />
        <div className="bt-timeline-markers">
          {markers.map((m, i) => (
            <button
              type="button" key={`${m.event}-${i}`} className={`bt-marker bt-marker-${m.status}`} style={{ left: `${m.at * 100}%` }}
              title={m.label} data-testid={`bt-timeline-marker-${i}`} onClick={() => onTime(m.time)}
            />
          ))}
        </div>
      </div>
      <button type="button" data-testid="bt-timeline-next" title="Next change" disabled={empty} onClick={() => jump(nextChange(times, time))}>▶</button>
      <button type="button" data-testid="bt-timeline-end" title="End" disabled={empty} onClick={() => onTime(span.end)}>»</button>
      <span className="bt-timeline-time" data-testid="bt-timeline-time">{time.toFixed(2)} s</span>
    </div>
  );
}
