/**
 * The distance probe: measures the model-space distance between two joints of the pose it
 * reads and broadcasts `message` with { active: true } when the condition starts to hold
 * (distance > greaterThan, or < lessThan) and { active: false } when it stops: e.g. "the
 * hand is farther than 0.6 m from the shoulder" (paper 4.3, shadow pose post-processing).
 */
import { computeWorldTransforms } from '../../skeleton/index.ts';
import type { Pose } from '../../pose/index.ts';
import { z } from '../../zod.ts';
import type { FrameContext, Message } from '../choreographer.ts';
import type { PoseProbe, PoseProbeType, PoseNodeBindContext } from '../pose-node-types.ts';

/** Parameters of a distance probe. */
export const DistanceProbeParamsSchema = z.strictObject({
  from: z.string().max(128),
  to: z.string().max(128),
  greaterThan: z.number().finite().optional(),
  lessThan: z.number().finite().optional(),
  message: z.string().min(1).max(128),
});
/** Parsed distance probe parameters. */
export type DistanceProbeParams = z.infer<typeof DistanceProbeParamsSchema>;

/** The probe's plain-data state. */
export interface DistanceProbeState {
  active: boolean;
  /** Last measured distance in metres. */
  distance: number;
}

class DistanceProbe implements PoseProbe {
  readonly state: DistanceProbeState = { active: false, distance: 0 };
  private readonly a: number;
  private readonly b: number;
  private readonly worldT: Float32Array;
  private readonly worldR: Float32Array;
  private readonly on: Message;
  private readonly off: Message;

  constructor(private readonly params: DistanceProbeParams, private readonly bind: PoseNodeBindContext) {
    const sk = bind.skeleton;
    const find = (name: string): number => {
      const j = sk.jointNames.indexOf(name);
      return j >= 0 ? j : ((sk.humanoid as Record<string, number | undefined>)[name] ?? -1);
    };
    this.a = find(params.from);
    this.b = find(params.to);
    this.worldT = new Float32Array(3 * sk.parents.length);
    this.worldR = new Float32Array(4 * sk.parents.length);
    this.on = { type: params.message, data: { active: true, probe: bind.id } };
    this.off = { type: params.message, data: { active: false, probe: bind.id } };
  }

  check(frame: FrameContext, pose: Pose): void {
    if (this.a < 0 || this.b < 0) return;
    computeWorldTransforms(this.bind.skeleton, pose.t, pose.r, this.worldT, this.worldR);
    const w = this.worldT, a3 = 3 * this.a, b3 = 3 * this.b;
    const dx = w[a3] - w[b3], dy = w[a3 + 1] - w[b3 + 1], dz = w[a3 + 2] - w[b3 + 2];
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    this.state.distance = d;
    const p = this.params;
    const holds = (p.greaterThan === undefined || d > p.greaterThan) && (p.lessThan === undefined || d < p.lessThan);
    if (holds !== this.state.active) {
      this.state.active = holds;
      frame.bus.broadcast(holds ? this.on : this.off);
    }
  }
}

/** The distance probe type, registered as "distance". */
export const distanceProbeType: PoseProbeType<DistanceProbeParams> = {
  type: 'distance',
  paramsSchema: DistanceProbeParamsSchema,
  description: 'Broadcasts when the distance between two joints crosses a bound.',
  create: (params, bind) => new DistanceProbe(params, bind),
};
