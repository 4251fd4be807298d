/**
 * Test rig for the three.js adapters: the built-in humanoid and its clips, a registry with
 * clipPlayer, threeMixer and threeCcdIk, coordinators built from small pose graph documents
 * and stepped together at 60 Hz.
 */
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { clipPlayerType } from '../../../src/choreographers/clip-player/index.ts';
import { threeCcdIkType } from '../../../src/choreographers/three-ccdik/index.ts';
import { threeMixerType } from '../../../src/choreographers/three-mixer/index.ts';
import { createClipLibrary, type ClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, standardFilterTypes, standardProbeTypes,
  type Coordinator, type PoseNodeRegistry, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import type { SkeletonDef } from '../../../src/core/skeleton/index.ts';

export const DT = 1 / 60;

/** The shared pieces: skeleton, clips, registry. */
export interface AdapterWorld {
  readonly skeleton: SkeletonDef;
  readonly clips: ClipLibrary;
  readonly registry: PoseNodeRegistry;
  /** A coordinator over a pose graph document (nodes and edges, optional params). */
  coordinator(doc: { nodes: unknown[]; edges: unknown[]; params?: Record<string, unknown> }): Coordinator;
}

export function makeAdapterWorld(): AdapterWorld {
  const skeleton = createBuiltinSkeleton();
  const clips = createClipLibrary(createBuiltinClips(skeleton));
  const registry = createPoseNodeRegistry(
    createChoreographerRegistry([clipPlayerType, threeMixerType, threeCcdIkType]), [...standardFilterTypes], [...standardProbeTypes],
  );
  return {
    skeleton, clips, registry,
    coordinator(doc) {
      const full = { kind: 'posegraph', schemaVersion: 1, ...doc };
      const v = validatePoseGraph(full as unknown as PoseGraphDef, registry, skeleton);
      if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
      return createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips });
    },
  };
}

/** A chain graph: each node feeds the next, the last feeds the output. */
export function chain(...nodes: { id: string; choreographer: string; params?: Record<string, unknown> }[]): { nodes: unknown[]; edges: unknown[] } {
  const all = [...nodes.map((n) => ({ type: 'choreographer', ...n })), { id: 'output', type: 'output' }];
  const edges = all.slice(1).map((n, i) => ({ from: all[i].id, to: n.id }));
  return { nodes: all, edges };
}

/** Steps coordinators together; `frame` counts. */
export class Stepper {
  frame = 0;
  readonly root: RootState;
  constructor(readonly coordinators: Coordinator[], position: [number, number, number] = [0, 0, 0], heading = 0) {
    this.root = { position: new Float64Array(position), velocity: new Float64Array(3), heading, angularVelocity: 0 };
  }
  step(n = 1): void {
    for (let i = 0; i < n; i++) {
      const clock = { dt: DT, time: this.frame * DT, frame: this.frame };
      for (const c of this.coordinators) c.update(clock, this.root, { next: () => 0.5 });
      this.frame++;
    }
  }
}

/** Angle in degrees between two unit quaternions (flat arrays), precise near zero. */
export { quatAngleDeg as angleDeg } from '../../helpers/quat.ts';

/** Same bytes. */
export function sameBits(a: Float32Array, b: Float32Array): boolean {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));
}
