/**
 * The joint-limit filter: clamps listed joints' local rotations relative to their rest
 * rotation, split into a swing (a cone of half-angle maxSwingDeg) and a twist about the
 * bone axis (within [minTwistDeg, maxTwistDeg]). The bone axis is the direction from the
 * joint to its first child at rest, else +Y.
 */
import { qMultiply, qNormalize, qSwingTwist } from '../../math/index.ts';
import type { Pose } from '../../pose/index.ts';
import { z } from '../../zod.ts';
import type { FrameContext } from '../choreographer.ts';
import type { PoseFilter, PoseFilterType, PoseNodeBindContext } from '../pose-node-types.ts';

const DEG = Math.PI / 180;

/** Parameters: one limit per joint (joint or canonical bone names). */
export const JointLimitParamsSchema = z.strictObject({
  limits: z.array(z.strictObject({
    joint: z.string().max(128),
    maxSwingDeg: z.number().min(0).max(180).default(180),
    minTwistDeg: z.number().min(-180).max(180).default(-180),
    maxTwistDeg: z.number().min(-180).max(180).default(180),
  })).max(256),
});
/** Parsed joint-limit parameters. */
export type JointLimitParams = z.infer<typeof JointLimitParamsSchema>;

class JointLimitFilter implements PoseFilter {
  readonly state = {};
  private readonly joints: Int16Array;
  /** Per limit: axis x y z, cos(maxSwing/2) swing bound as angle, min and max twist (radians). */
  private readonly table: Float64Array;
  private readonly restInv: Float64Array;
  private readonly tmp = new Float64Array(16);

  constructor(params: JointLimitParams, bind: PoseNodeBindContext) {
    const sk = bind.skeleton;
    const humanoid = sk.humanoid as Record<string, number | undefined>;
    const limits = params.limits
      .map((l) => ({ ...l, j: sk.jointNames.indexOf(l.joint) >= 0 ? sk.jointNames.indexOf(l.joint) : humanoid[l.joint] ?? -1 }))
      .filter((l) => l.j >= 0);
    this.joints = Int16Array.from(limits, (l) => l.j);
    this.table = new Float64Array(6 * limits.length);
    this.restInv = new Float64Array(4 * limits.length);
    limits.forEach((l, k) => {
      let ax = 0, ay = 1, az = 0;
      const child = Array.prototype.findIndex.call(sk.parents, (p: number) => p === l.j);
      if (child >= 0) {
        const x = sk.restT[3 * child], y = sk.restT[3 * child + 1], z = sk.restT[3 * child + 2];
        const len = Math.sqrt(x * x + y * y + z * z);
        if (len > 1e-9) { ax = x / len; ay = y / len; az = z / len; }
      }
      this.table.set([ax, ay, az, l.maxSwingDeg * DEG, l.minTwistDeg * DEG, l.maxTwistDeg * DEG], 6 * k);
      const r = sk.restR;
      this.restInv.set([-r[4 * l.j], -r[4 * l.j + 1], -r[4 * l.j + 2], r[4 * l.j + 3]], 4 * k);
    });
  }

  apply(_frame: FrameContext, pose: Pose): void {
    const tmp = this.tmp, r = pose.r, table = this.table;
    for (let k = 0; k < this.joints.length; k++) {
      const j4 = 4 * this.joints[k], t = 6 * k;
      // delta = restInv * local: the rotation away from rest, in the joint's rest frame.
      qMultiply(tmp, 0, this.restInv, 4 * k, r, j4);
      qSwingTwist(tmp, 4, tmp, 8, tmp, 0, table, t);
      clampAngle(tmp, 4, table, t + 3);
      clampTwist(tmp, 8, table, t);
      qMultiply(tmp, 0, tmp, 4, tmp, 8); // swing * twist
      // local = rest * delta
      tmp[12] = -this.restInv[4 * k]; tmp[13] = -this.restInv[4 * k + 1]; tmp[14] = -this.restInv[4 * k + 2]; tmp[15] = this.restInv[4 * k + 3];
      qMultiply(tmp, 0, tmp, 12, tmp, 0);
      qNormalize(r, j4, tmp, 0);
    }
  }
}

/**
 * Scales the rotation at q[o] so its angle is at most table[m] radians. Bounds come in the
 * table, not as arguments, so that no double is boxed across the call.
 */
function clampAngle(q: Float64Array, o: number, table: Float64Array, m: number): void {
  const maxAngle = table[m];
  let x = q[o], y = q[o + 1], z = q[o + 2], w = q[o + 3];
  if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
  const s = Math.sqrt(x * x + y * y + z * z);
  const angle = 2 * Math.atan2(s, w);
  if (angle <= maxAngle || s < 1e-12) return;
  const k = Math.sin(maxAngle / 2) / s;
  q[o] = x * k; q[o + 1] = y * k; q[o + 2] = z * k; q[o + 3] = Math.cos(maxAngle / 2);
}

/** Clamps a twist about the unit axis table[t..t+2] to a signed angle in [table[t+4], table[t+5]]. */
function clampTwist(q: Float64Array, o: number, table: Float64Array, t: number): void {
  const ax = table[t], ay = table[t + 1], az = table[t + 2], lo = table[t + 4], hi = table[t + 5];
  const p = q[o] * ax + q[o + 1] * ay + q[o + 2] * az;
  let angle = 2 * Math.atan2(p, q[o + 3]);
  if (angle > Math.PI) angle -= 2 * Math.PI;
  else if (angle < -Math.PI) angle += 2 * Math.PI;
  if (angle >= lo && angle <= hi) return;
  const c = angle < lo ? lo : hi;
  const s = Math.sin(c / 2);
  q[o] = ax * s; q[o + 1] = ay * s; q[o + 2] = az * s; q[o + 3] = Math.cos(c / 2);
}

/** The joint-limit filter type, registered as "jointLimit". */
export const jointLimitFilterType: PoseFilterType<JointLimitParams> = {
  type: 'jointLimit',
  paramsSchema: JointLimitParamsSchema,
  description: 'Clamps joints to a swing cone and a twist range around their rest rotation.',
  create: (params, bind) => new JointLimitFilter(params, bind),
};
