/**
 * Runs scene navigation headless at a fixed rate until every agent has arrived (or failed),
 * or for a given simulated time, and returns the SteerBench-style metrics (nav-metrics.ts).
 * The scenario tests and `npm run scenario` share it; `step` lets the caller step a whole
 * world instead of navigation alone.
 */
import { NAV_ARRIVED, NAV_FAILED } from './nav-agents.ts';
import type { NavLayer } from './nav-layer.ts';
import { createNavMetrics, type NavMetrics } from './nav-metrics.ts';
import type { NavBoxDef } from './nav-schema.ts';

/** Options of a scenario run. */
export interface NavScenarioOptions {
  /** Simulated seconds at most. */
  readonly durationS: number;
  /** Steps per second. Default 60. */
  readonly rate?: number;
  /** Obstacles counted for obstacle collisions. */
  readonly boxes?: readonly NavBoxDef[];
  /** Steps the simulation one frame (frame index given). */
  readonly step: (frame: number) => void;
  /** Wall clock in ms, injected by the host (core reads no clock of its own); without one, wallMsPerFrame is NaN. */
  readonly now?: () => number;
  /** Called after each step (tests hook their own checks here). */
  readonly afterStep?: (frame: number) => void;
}

/** True when every agent of the layer has arrived or failed. */
export function allSettled(layer: NavLayer): boolean {
  const a = layer.agents;
  for (let i = 0; i < a.n; i++) if (a.active[i] === 1 && a.status[i] !== NAV_ARRIVED && a.status[i] !== NAV_FAILED && layer.goals(i).length > 0) return false;
  return true;
}

/** Runs the scenario; returns its metrics. */
export function runNavScenario(layer: NavLayer, options: NavScenarioOptions): NavMetrics {
  const rate = options.rate ?? 60;
  const now = options.now ?? (() => NaN);
  const metrics = createNavMetrics(layer, options.boxes ?? []);
  const maxFrames = Math.ceil(options.durationS * rate);
  let frame = 0, wall = 0;
  while (frame < maxFrames && !allSettled(layer)) {
    const t0 = now();
    options.step(frame);
    wall += now() - t0;
    metrics.sample(1 / rate);
    options.afterStep?.(frame);
    frame++;
  }
  return metrics.result(frame / rate, wall, frame);
}
