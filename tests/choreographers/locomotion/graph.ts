/**
 * A coordinator over a one-node pose graph (locomotion -> output) on the built-in skeleton
 * and clips, for the tests that go through the coordinator (snapshot, allocation, messages).
 */
import { locomotionType } from '../../../src/choreographers/locomotion/index.ts';
import { createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, type Coordinator, type RootState } from '../../../src/core/coordinator/index.ts';
import type { GroundQuery } from '../../../src/core/ground/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { builtin } from './rig.ts';

/** A coordinator running one locomotion node with `params`. */
export function makeLocomotionCoordinator(params: Record<string, unknown> = {}, ground?: GroundQuery): Coordinator {
  const { skeleton, library } = builtin();
  const registry = createPoseNodeRegistry(createChoreographerRegistry([locomotionType]));
  const doc: PoseGraphDef = {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [
      { id: 'loco', type: 'choreographer', choreographer: 'locomotion', params },
      { id: 'output', type: 'output' },
    ],
    edges: [{ from: 'loco', to: 'output' }],
  };
  const v = validatePoseGraph(doc, registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  return createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips: library, ground });
}

/** Root motion for frame k of a test path: speeds up, turns, strafes, stops (no allocation). */
export function driveRoot(root: RootState, k: number, dt: number): void {
  const t = k * dt;
  const phase = t % 12;
  const speed = phase < 4 ? phase : phase < 8 ? 4 - (phase - 4) * 0.8 : Math.max(0, 0.8 - (phase - 8) * 0.4);
  const travel = phase < 6 ? 0.2 * Math.sin(t) : phase < 9 ? 1.2 : 2.5;
  root.velocity[0] = speed * Math.sin(travel);
  root.velocity[2] = speed * Math.cos(travel);
  root.angularVelocity = phase > 10 ? 1.2 : 0.1 * Math.cos(t);
  root.heading += root.angularVelocity * dt;
  root.position[0] += root.velocity[0] * dt;
  root.position[2] += root.velocity[2] * dt;
}
