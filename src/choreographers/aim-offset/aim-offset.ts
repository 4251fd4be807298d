/**
 * The aim offset: a transformer that turns a chain of joints (spine to head by default) by a
 * yaw and a pitch in model space, each joint taking its share of the total, on top of the
 * input pose it is given. Yaw and pitch come from pose graph parameters (a value in [-1, 1]
 * times the maximum angle) when the node names them, else from `aim` messages.
 *
 * Messages: `aim` { yawDeg, pitchDeg }.
 */
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { qMultiply } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { maskFromList, maskJointList, type SkeletonDef } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';

const DEG = Math.PI / 180;

/** Parameters of an aim offset node. */
export const AimOffsetParamsSchema = z.strictObject({
  /** Pose graph parameter driving yaw, in [-1, 1] of maxYawDeg. */
  yawParam: z.string().max(128).optional(),
  /** Pose graph parameter driving pitch, in [-1, 1] of maxPitchDeg (positive looks up). */
  pitchParam: z.string().max(128).optional(),
  maxYawDeg: z.number().finite().min(0).max(180).default(70),
  maxPitchDeg: z.number().finite().min(0).max(90).default(35),
});
/** Parsed aim offset parameters. */
export type AimOffsetParams = z.infer<typeof AimOffsetParamsSchema>;

/** The aim offset's plain-data state: the angles last set by message. */
export interface AimOffsetState {
  yawDeg: number;
  pitchDeg: number;
}

class AimOffset implements Choreographer {
  readonly state: AimOffsetState = { yawDeg: 0, pitchDeg: 0 };
  private readonly chain: Int16Array;
  private readonly inChain: Uint8Array;
  private readonly yawIndex: number;
  private readonly pitchIndex: number;
  /** Scratch: model-space rotation per joint (4 floats) and one delta quaternion. */
  private readonly world: Float64Array;
  private readonly tmp = new Float64Array(8);

  constructor(private readonly params: AimOffsetParams, private readonly skeleton: SkeletonDef, bind: BindContext) {
    this.chain = maskJointList(bind.mask);
    this.inChain = bind.mask;
    this.yawIndex = params.yawParam ? bind.paramIndex(params.yawParam) : -1;
    this.pitchIndex = params.pitchParam ? bind.paramIndex(params.pitchParam) : -1;
    this.world = new Float64Array(4 * skeleton.parents.length);
  }

  update(frame: FrameContext, shadow: Pose): void {
    const share = this.chain.length > 0 ? 1 / this.chain.length : 0;
    const yawDeg = this.yawIndex >= 0 ? clamp1(frame.params[this.yawIndex]) * this.params.maxYawDeg : this.state.yawDeg;
    const pitchDeg = this.pitchIndex >= 0 ? clamp1(frame.params[this.pitchIndex]) * this.params.maxPitchDeg : this.state.pitchDeg;
    const yaw = yawDeg * DEG * share, pitch = pitchDeg * DEG * share;
    // delta = Ry(yaw) * Rx(-pitch), in model space (the character faces +Z, so -X pitch looks up).
    const cy = Math.cos(yaw / 2), sy = Math.sin(yaw / 2), cp = Math.cos(-pitch / 2), sp = Math.sin(-pitch / 2);
    const dx = cy * sp, dy = sy * cp, dz = -sy * sp, dw = cy * cp;
    const parents = this.skeleton.parents, world = this.world, r = shadow.r, tmp = this.tmp;
    for (let j = 0; j < parents.length; j++) {
      const p = parents[j], j4 = 4 * j;
      if (this.inChain[j] === 1 && p >= 0) {
        // local' = conj(Wp) * delta * Wp * local, so that W' = delta * Wp * local.
        const p4 = 4 * p;
        const px = world[p4], py = world[p4 + 1], pz = world[p4 + 2], pw = world[p4 + 3];
        tmp[0] = dx; tmp[1] = dy; tmp[2] = dz; tmp[3] = dw;
        tmp[4] = -px; tmp[5] = -py; tmp[6] = -pz; tmp[7] = pw;
        qMultiply(tmp, 0, tmp, 4, tmp, 0); // conj(Wp) * delta
        tmp[4] = px; tmp[5] = py; tmp[6] = pz; tmp[7] = pw;
        qMultiply(tmp, 0, tmp, 0, tmp, 4); // ... * Wp
        qMultiply(tmp, 0, tmp, 0, r, j4); // ... * local
        const inv = 1 / Math.sqrt(tmp[0] * tmp[0] + tmp[1] * tmp[1] + tmp[2] * tmp[2] + tmp[3] * tmp[3]);
        r[j4] = tmp[0] * inv; r[j4 + 1] = tmp[1] * inv; r[j4 + 2] = tmp[2] * inv; r[j4 + 3] = tmp[3] * inv;
      }
      if (p < 0) {
        world[j4] = r[j4]; world[j4 + 1] = r[j4 + 1]; world[j4 + 2] = r[j4 + 2]; world[j4 + 3] = r[j4 + 3];
      } else {
        qMultiply(world, j4, world, 4 * p, r, j4);
      }
    }
  }

  receive(message: Message): void {
    if (message.type !== 'aim') return;
    const d = (message.data ?? {}) as { yawDeg?: unknown; pitchDeg?: unknown };
    if (typeof d.yawDeg === 'number' && Number.isFinite(d.yawDeg)) this.state.yawDeg = d.yawDeg;
    if (typeof d.pitchDeg === 'number' && Number.isFinite(d.pitchDeg)) this.state.pitchDeg = d.pitchDeg;
  }
}

function clamp1(x: number): number {
  return x > 1 ? 1 : x < -1 ? -1 : x === x ? x : 0;
}

/** The aim offset type, registered as "aimOffset". Default joints: spine, chest, upperChest, neck, head. */
export const aimOffsetType: ChoreographerType<AimOffsetParams> = {
  type: 'aimOffset',
  kind: 'transformer',
  paramsSchema: AimOffsetParamsSchema,
  description: 'Turns a spine-to-head chain by a yaw and pitch on top of its input pose.',
  defaultJoints: (skeleton) => maskFromList(skeleton, ['spine', 'chest', 'upperChest', 'neck', 'head']).mask,
  create: (params, bind) => new AimOffset(params, bind.skeleton, bind),
};
