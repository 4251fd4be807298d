/**
 * Test rig for the physical reaction: the built-in humanoid playing a clip through a
 * physicalReaction node, and a second coordinator playing the same clip alone (the input
 * the reaction sees, frame for frame), stepped together at 60 Hz.
 */
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { clipPlayerType } from '../../../src/choreographers/clip-player/index.ts';
import { createPhysicalReactionType, loadRapier, type RapierModule } from '../../../src/choreographers/physical-reaction/index.ts';
import { createClipLibrary, type ClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, standardFilterTypes, standardProbeTypes,
  type Coordinator, type PoseNodeRegistry, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';

export const DT = 1 / 60;

let rapierPromise: Promise<RapierModule> | null = null;
/** Rapier, loaded once per test file. */
export function rapier(): Promise<RapierModule> {
  rapierPromise ??= loadRapier();
  return rapierPromise;
}

function coordinatorFor(doc: unknown, registry: PoseNodeRegistry, skeleton: SkeletonDef, clips: ClipLibrary): Coordinator {
  const v = validatePoseGraph(doc as PoseGraphDef, registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  return createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips });
}

/** A reacting character and its plain-clip twin. */
export interface ReactionRig {
  readonly skeleton: SkeletonDef;
  readonly coordinator: Coordinator;
  readonly reference: Coordinator;
  readonly root: RootState;
  frame: number;
  /** Steps both coordinators one frame. */
  step(): void;
}

export async function makeReactionRig(params: Record<string, unknown>, clip = 'idle', heading = 0): Promise<ReactionRig> {
  const skeleton = createBuiltinSkeleton();
  const clips = createClipLibrary(createBuiltinClips(skeleton));
  const registry = createPoseNodeRegistry(
    createChoreographerRegistry([clipPlayerType, createPhysicalReactionType(await rapier())]),
    [...standardFilterTypes], [...standardProbeTypes],
  );
  const nodes = [
    { id: 'clip', type: 'choreographer', choreographer: 'clipPlayer', params: { clip } },
    { id: 'react', type: 'choreographer', choreographer: 'physicalReaction', params },
    { id: 'output', type: 'output' },
  ];
  const doc = { kind: 'posegraph', schemaVersion: 1, nodes, edges: [{ from: 'clip', to: 'react' }, { from: 'react', to: 'output' }] };
  const refDoc = { kind: 'posegraph', schemaVersion: 1, nodes: [nodes[0], nodes[2]], edges: [{ from: 'clip', to: 'output' }] };
  const root: RootState = { position: new Float64Array([1.5, 0, -2]), velocity: new Float64Array(3), heading, angularVelocity: 0 };
  const rng = { next: () => 0.5 };
  const rig: ReactionRig = {
    skeleton, root, frame: 0,
    coordinator: coordinatorFor(doc, registry, skeleton, clips),
    reference: coordinatorFor(refDoc, registry, skeleton, clips),
    step() {
      const clock = { dt: DT, time: rig.frame * DT, frame: rig.frame };
      rig.coordinator.update(clock, root, rng);
      rig.reference.update(clock, root, rng);
      rig.frame++;
    },
  };
  return rig;
}

/** Model-space transforms of a pose (3 / 4 floats per joint). */
export function modelSpace(skeleton: SkeletonDef, t: Float32Array, r: Float32Array): { t: Float64Array; r: Float64Array } {
  const n = skeleton.parents.length;
  const out = { t: new Float64Array(3 * n), r: new Float64Array(4 * n) };
  computeWorldTransforms(skeleton, t, r, out.t, out.r);
  return out;
}

/** World position of joint j: root + Ry(heading) * model. */
export function worldPoint(root: RootState, model: Float64Array, j: number): [number, number, number] {
  const c = Math.cos(root.heading), s = Math.sin(root.heading);
  const x = model[3 * j], y = model[3 * j + 1], z = model[3 * j + 2];
  return [root.position[0] + c * x + s * z, root.position[1] + y, root.position[2] - s * x + c * z];
}

/** Angle in degrees between two unit quaternions (flat arrays), precise near zero. */
export { quatAngleDeg as angleDeg } from '../../helpers/quat.ts';

/** Sends an impulse (N s, along the character's own axes) at joint `joint`'s current world position. */
export function hit(rig: ReactionRig, joint: string, local: readonly [number, number, number]): boolean {
  const j = rig.skeleton.jointNames.indexOf(joint);
  const m = modelSpace(rig.skeleton, rig.coordinator.finalPose.t, rig.coordinator.finalPose.r);
  const c = Math.cos(rig.root.heading), s = Math.sin(rig.root.heading);
  const impulse = [c * local[0] + s * local[2], local[1], -s * local[0] + c * local[2]];
  return rig.coordinator.send('react', { type: 'impulse', data: { point: worldPoint(rig.root, m.t, j), impulse } });
}

/** The flexion in degrees of a local rotation about a unit hinge axis (its twist). */
export function flexionDeg(r: Float32Array, j: number, axis: readonly [number, number, number]): number {
  let x = r[4 * j], y = r[4 * j + 1], z = r[4 * j + 2], w = r[4 * j + 3];
  if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
  return (2 * Math.atan2(x * axis[0] + y * axis[1] + z * axis[2], w) * 180) / Math.PI;
}

/** True when every float of the pose is finite. */
export function allFinite(t: Float32Array, r: Float32Array): boolean {
  for (let i = 0; i < t.length; i++) if (!Number.isFinite(t[i])) return false;
  for (let i = 0; i < r.length; i++) if (!Number.isFinite(r[i])) return false;
  return true;
}
