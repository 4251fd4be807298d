/**
 * The transport under the viewer: play, pause, step (one frame, or the count beside it),
 * speed (0.25x to 4x), reset, the simulated time and frame, and the timeline slider that
 * scrubs this run (0 to the furthest frame reached) by re-simulating from the nearest
 * snapshot. When the document has errors it says that the last valid scene is running; while
 * an edit re-simulates a long run, how far it has come.
 */
import { useState } from 'react';
import { jsonPath } from '../../core/diagnostics/index.ts';
import { PLAY_SPEEDS } from './play-clock.ts';
import { useApp, useRunner } from './session-context.ts';

/** The transport bar. */
export function TransportBar() {
  const { session } = useApp();
  const runner = session.runner;
  const playing = useRunner((s) => s.playing);
  const speed = useRunner((s) => s.speed);
  const frame = useRunner((s) => s.frame);
  const time = useRunner((s) => s.time);
  const maxFrame = useRunner((s) => s.maxFrame);
  const hasSim = useRunner((s) => s.sim !== null);
  const blocked = useRunner((s) => s.blocked);
  const failure = useRunner((s) => s.failure);
  const catchUp = useRunner((s) => s.catchUp);
  const [count, setCount] = useState('1');
  const n = Math.max(1, Math.min(6000, Math.floor(Number(count)) || 1));
  return (
    <div className="ed-transport" data-testid="transport">
      <div className="ed-transport-buttons" role="toolbar" aria-label="Transport">
        <button type="button" data-testid="transport-play" disabled={playing || !hasSim} onClick={() => runner.play()} title="Play">▶ Play</button>
        <button type="button" data-testid="transport-pause" disabled={!playing} onClick={() => runner.pause()} title="Pause">❚❚ Pause</button>
        <button type="button" data-testid="transport-step" disabled={!hasSim} onClick={() => runner.step(n)} title="Step frames">Step</button>
        <input className="ed-step-count" data-testid="transport-step-count" aria-label="Frames per step" value={count} onChange={(e) => setCount(e.target.value)} />
        <button type="button" data-testid="transport-reset" disabled={!hasSim} onClick={() => runner.reset()} title="Back to frame 0, no inputs">Reset</button>
        <label className="ed-speed">
          speed
          <select data-testid="transport-speed" value={String(speed)} onChange={(e) => runner.setSpeed(Number(e.target.value))}>
            {PLAY_SPEEDS.map((s) => <option key={s} value={String(s)}>{s}x</option>)}
          </select>
        </label>
        <span className="ed-time" data-testid="transport-time" data-frame={frame}>{time.toFixed(2)} s · frame {frame}</span>
      </div>
      <input
        type="range" className="ed-timeline" data-testid="transport-timeline" aria-label="Timeline (simulated frames)"
        min={0} max={Math.max(1, maxFrame)} step={1} value={frame} disabled={!hasSim || maxFrame === 0}
        onChange={(e) => runner.seek(Number(e.target.value))}
      />
      {blocked.length > 0 && (
        <div className="ed-blocked" data-testid="run-blocked" role="status">
          The document has {blocked.filter((d) => d.severity === 'error').length} error(s); the last valid scene is running.
          <ul>{blocked.slice(0, 4).map((d, i) => <li key={i}>{jsonPath(d.path)}: {d.message}</li>)}</ul>
        </div>
      )}
      {catchUp !== null && (
        <div className="ed-catchup" data-testid="run-catching-up" role="status">Re-simulating the edit: frame {frame} of {catchUp.target}</div>
      )}
      {failure !== null && <div className="ed-blocked" data-testid="run-failure" role="alert">The simulation stopped: {failure}</div>}
    </div>
  );
}
