/**
 * The monitor's view of the running scene: a copy of the scheduler's status log and the
 * simulated time, refreshed at most every `intervalMs` while playing (the log grows every
 * behavior tick; re-colouring a behavior canvas 60 times a second is wasted work) and at once
 * when the run is paused, stepped or scrubbed. A new array only when the log has grown or was
 * replaced (a restore rebuilds the stage), so components can memo on it.
 */
import { useEffect, useState } from 'react';
import type { SchedulerLogEntry } from '../../behavior/scheduler/index.ts';
import type { SceneRunner } from './scene-runner.ts';

/** What the monitor shows. */
export interface MonitorView {
  readonly log: readonly SchedulerLogEntry[];
  /** Simulated seconds of the running scene. */
  readonly time: number;
}

/** The default refresh interval while playing, milliseconds. */
export const MONITOR_INTERVAL_MS = 150;

/** The monitor view of a runner (see the file comment). */
export function useMonitor(runner: SceneRunner, intervalMs = MONITOR_INTERVAL_MS): MonitorView {
  const [view, setView] = useState<MonitorView>(() => ({ log: [], time: 0 }));
  useEffect(() => {
    let source: readonly SchedulerLogEntry[] | null = null;
    let copy: readonly SchedulerLogEntry[] = [];
    const read = (): void => {
      const sim = runner.state.getState().sim;
      const log = sim?.stage.scheduler.log ?? [];
      if (log !== source || log.length !== copy.length) {
        source = log;
        copy = log.slice();
      }
      const time = sim?.time ?? 0;
      setView((v) => (v.log === copy && v.time === time ? v : { log: copy, time }));
    };
    let timer: ReturnType<typeof setTimeout> | null = null;
    let last = 0;
    const update = (): void => {
      timer = null;
      last = performance.now();
      read();
    };
    read();
    const unsubscribe = runner.state.subscribe((s, prev) => {
      if (s.revision === prev.revision && s.sim === prev.sim) return;
      if (!s.playing) {
        if (timer !== null) clearTimeout(timer);
        update();
      } else if (timer === null) {
        timer = setTimeout(update, Math.max(0, intervalMs - (performance.now() - last)));
      }
    });
    return () => {
      unsubscribe();
      if (timer !== null) clearTimeout(timer);
    };
  }, [runner, intervalMs]);
  return view;
}
