/**
 * The temporal smoothing filter: each frame the output moves from its previous value toward
 * the input by the fraction 1 - 2^(-dt / halfLifeS) (translations lerped, rotations nlerped
 * along the shorter arc), which removes jitter and pops at the cost of lag.
 */
import type { Pose } from '../../pose/index.ts';
import { z } from '../../zod.ts';
import type { FrameContext } from '../choreographer.ts';
import type { PoseFilter, PoseFilterType, PoseNodeBindContext } from '../pose-node-types.ts';

/** Parameters: the half-life in seconds (how long until half of a step is followed). */
export const SmoothParamsSchema = z.strictObject({
  halfLifeS: z.number().finite().positive().max(10).default(0.05),
});
/** Parsed smoothing parameters. */
export type SmoothParams = z.infer<typeof SmoothParamsSchema>;

/** The smoothing filter's plain-data state: its previous output. */
export interface SmoothState {
  t: Float32Array;
  r: Float32Array;
  primed: boolean;
}

class SmoothFilter implements PoseFilter {
  readonly state: SmoothState;

  constructor(private readonly params: SmoothParams, bind: PoseNodeBindContext) {
    const n = bind.skeleton.parents.length;
    this.state = { t: new Float32Array(3 * n), r: new Float32Array(4 * n), primed: false };
  }

  apply(frame: FrameContext, pose: Pose): void {
    const s = this.state;
    if (!s.primed) {
      s.t.set(pose.t);
      s.r.set(pose.r);
      s.primed = true;
      return;
    }
    const a = 1 - Math.pow(2, -frame.dt / this.params.halfLifeS);
    const b = 1 - a;
    const pt = pose.t, pr = pose.r, st = s.t, sr = s.r;
    for (let i = 0; i < pt.length; i++) {
      const v = st[i] * b + pt[i] * a;
      st[i] = v;
      pt[i] = v;
    }
    for (let i = 0; i < pr.length; i += 4) {
      const x1 = pr[i], y1 = pr[i + 1], z1 = pr[i + 2], w1 = pr[i + 3];
      const k = sr[i] * x1 + sr[i + 1] * y1 + sr[i + 2] * z1 + sr[i + 3] * w1 < 0 ? -a : a;
      const x = sr[i] * b + x1 * k, y = sr[i + 1] * b + y1 * k, z = sr[i + 2] * b + z1 * k, w = sr[i + 3] * b + w1 * k;
      const inv = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
      sr[i] = pr[i] = x * inv;
      sr[i + 1] = pr[i + 1] = y * inv;
      sr[i + 2] = pr[i + 2] = z * inv;
      sr[i + 3] = pr[i + 3] = w * inv;
    }
  }
}

/** The smoothing filter type, registered as "smooth". */
export const smoothFilterType: PoseFilterType<SmoothParams> = {
  type: 'smooth',
  paramsSchema: SmoothParamsSchema,
  description: 'Follows its input with a half-life, removing jitter and pops.',
  create: (params, bind) => new SmoothFilter(params, bind),
};
