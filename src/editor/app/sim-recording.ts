/**
 * The inputs of one run (events started, messages sent, at the frames they came) and how a
 * simulation is brought to a frame with them. The recording outlives any one simulation: a
 * rebuilt simulation (the document changed) or a restored one (a scrub) replays it, so the
 * same inputs land on the same frames. Invariant: the simulation's own `inputs()` is always
 * a prefix of the recording; the next input to apply is `recording[sim.inputs().length]`.
 * An input the simulation refuses (its event was deleted from the document) is dropped from
 * the recording.
 */
import type { SceneSimulation, SimulationInput, SimulationSnapshot } from '../../runtime/scene/index.ts';
import { addSnapshot, SNAPSHOT_EVERY } from './snapshot-list.ts';

/** Applies one recorded input through the simulation's recording API. Throws what it throws. */
export function applyInput(sim: SceneSimulation, input: SimulationInput): void {
  switch (input.kind) {
    case 'event':
      sim.startEvent(input.event, input.args, input.priority !== undefined ? { priority: input.priority } : {});
      return;
    case 'message': sim.message(input.name, input.data); return;
    case 'bodyStart': sim.bodyStart(input.character, input.capability, input.args); return;
    case 'bodyStop': sim.bodyStop(input.character, input.capability); return;
    case 'actorStart': sim.actorStart(input.character, input.capability, input.args); return;
  }
}

/** Applies every recorded input due at or before the simulation's frame that it has not had yet. */
export function applyDueInputs(sim: SceneSimulation, recording: SimulationInput[]): void {
  for (;;) {
    const next = recording[sim.inputs().length];
    if (next === undefined || next.frame > sim.frame) return;
    const at = sim.inputs().length;
    try {
      applyInput(sim, next);
      // the simulation records it at its own frame (later than asked, after a cut)
      recording[at] = sim.inputs()[at];
    } catch {
      // the document no longer has what it names (a deleted event): the run goes on without it
      recording.splice(at, 1);
    }
  }
}

/**
 * Steps `sim` forward to `frame`, applying the recording's inputs at their frames and adding
 * a snapshot every SNAPSHOT_EVERY frames (before that frame's inputs). Does nothing when the
 * simulation is at or past `frame`, apart from applying what is due.
 */
export function advanceTo(sim: SceneSimulation, recording: SimulationInput[], frame: number, snapshots: SimulationSnapshot[]): void {
  applyDueInputs(sim, recording);
  while (sim.frame < frame) {
    sim.step(1);
    if (sim.frame % SNAPSHOT_EVERY === 0) addSnapshot(snapshots, sim.snapshot());
    applyDueInputs(sim, recording);
  }
}

/** Cuts the recording back to what the simulation has had (a new input rewrites the future). */
export function truncateRecording(sim: SceneSimulation, recording: SimulationInput[]): void {
  recording.length = Math.min(recording.length, sim.inputs().length);
}
