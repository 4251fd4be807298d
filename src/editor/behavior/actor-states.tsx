/**
 * `<ActorStates actors>`: each character's current state (idle, running its personal tree,
 * terminating, in an event) and the event or tree it runs, as the monitor reads them from
 * the log at the chosen time. Clicking a row picks that character's tree instance.
 */
import type { ReactElement } from 'react';
import type { ActorMonitorState } from './status-log.ts';
import './behavior-editor.css';

export interface ActorStatesProps {
  readonly actors: readonly ActorMonitorState[];
  /** The instance shown on the canvas, highlighted. */
  readonly instance?: string;
  readonly onPickInstance?: (instance: string) => void;
}

/** The characters' states. */
export function ActorStates({ actors, instance, onPickInstance }: ActorStatesProps): ReactElement {
  return (
    <table className="bt-actors" data-testid="bt-actors">
      <thead><tr><th>character</th><th>state</th><th>event / tree</th><th>since</th></tr></thead>
      <tbody>
        {actors.map((a) => (
          <tr
            key={a.actor} data-testid={`bt-actor-${a.actor}`} data-state={a.state}
            className={`bt-actor-${a.state}${a.instance !== null && a.instance === instance ? ' bt-actor-shown' : ''}`}
            onClick={() => { if (a.instance !== null) onPickInstance?.(a.instance); }}
          >
            <td>{a.actor}</td>
            <td>{a.state}</td>
            <td>{a.event ?? a.instance ?? '—'}</td>
            <td>{a.since.toFixed(2)} s</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}
