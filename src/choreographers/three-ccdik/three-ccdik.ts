/**
 * The three.js CCDIKSolver adapter: a transformer that writes its input pose into the bones
 * of a THREE.SkinnedMesh (an empty geometry bound to a THREE.Skeleton of bones built from the
 * character's skeleton, plus one target bone), places the target bone at the point to reach,
 * runs an unmodified CCDIKSolver over an arm chain (upper arm and forearm, the elbow limited
 * through its link's rotationMin / rotationMax) and reads the chain's bones back. The
 * second example of an off-the-shelf controller used as a choreographer as it is.
 *
 * Messages: `reachFor` { target: [x, y, z] world }, `stop`. The chain's blend factor (the
 * solver's own) rises to 1 over fadeTime after `reachFor` and falls back to 0 after `stop`;
 * at 0 the input passes through untouched. Status: "idle", "reaching".
 */
import { Bone, BufferGeometry, Skeleton, SkinnedMesh, Vector3 } from 'three';
import { createThreeBones } from '../three-bones/index.ts';
import { CCDIKSolver, type IK } from 'three/examples/jsm/animation/CCDIKSolver.js';
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { namedMask, type SkeletonDef } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';

const DEG = Math.PI / 180;

/** Parameters of a three.js CCD IK node. */
export const ThreeCcdIkParamsSchema = z.strictObject({
  /** Which arm reaches. */
  arm: z.enum(['left', 'right']).default('right'),
  /** CCD iterations per frame (the solver's `iteration`). */
  iterations: z.number().int().min(1).max(64).default(12),
  /** Elbow flexion limit (the forearm link's rotationMax / rotationMin about its hinge). */
  elbowMaxDeg: z.number().finite().min(1).max(180).default(150),
  /** Seconds for the chain's blend factor to go from 0 to 1 (and back after `stop`). */
  fadeTime: z.number().finite().min(0).max(5).default(0.25),
});
/** Parsed CCD IK parameters. */
export type ThreeCcdIkParams = z.infer<typeof ThreeCcdIkParamsSchema>;

/** Messages: `reachFor` { target }, `stop`. */
export const ThreeCcdIkMessages = {
  reachFor: z.strictObject({ target: z.tuple([z.number(), z.number(), z.number()]) }),
  stop: z.strictObject({}).optional(),
} as const;

/** The adapter's plain-data state. */
export interface ThreeCcdIkState {
  reaching: boolean;
  /** World target. */
  target: Float64Array;
  /** The chain's blend factor in [0, 1]. */
  weight: number;
}

/** True for an array of three finite numbers (a loop: no closure on a path a message may take every frame). */
function isFinite3(p: unknown): p is [number, number, number] {
  if (!Array.isArray(p) || p.length !== 3) return false;
  for (let k = 0; k < 3; k++) {
    const x: unknown = p[k];
    if (typeof x !== 'number' || !Number.isFinite(x)) return false;
  }
  return true;
}

/** A SkinnedMesh with one bone per joint and a target bone at the end of the bone list. */
function createRig(skeleton: SkeletonDef): { mesh: SkinnedMesh; bones: Bone[]; target: Bone } {
  const mesh = new SkinnedMesh(new BufferGeometry());
  const { root: container, bones } = createThreeBones(skeleton);
  mesh.add(container);
  const target = new Bone();
  target.name = '__ikTarget';
  mesh.add(target);
  mesh.updateMatrixWorld(true);
  mesh.bind(new Skeleton([...bones, target]));
  return { mesh, bones, target };
}

class ThreeCcdIkAdapter implements Choreographer {
  readonly state: ThreeCcdIkState = { reaching: false, target: new Float64Array(3), weight: 0 };
  private readonly mesh: SkinnedMesh | null = null;
  private readonly bones: Bone[] = [];
  private readonly target: Bone | null = null;
  private readonly solver: CCDIKSolver | null = null;
  private readonly ik: IK | null = null;
  /** The chain's joints (written back) and every joint (written in). */
  private readonly chain: Int16Array = new Int16Array(0);

  constructor(private readonly params: ThreeCcdIkParams, private readonly bind: BindContext) {
    const sk = bind.skeleton, h = sk.humanoid;
    const side = params.arm === 'left' ? 'left' : 'right';
    const upper = h[`${side}UpperArm`], lower = h[`${side}LowerArm`], hand = h[`${side}Hand`];
    if (upper === undefined || lower === undefined || hand === undefined || sk.parents[hand] !== lower || sk.parents[lower] !== upper) {
      bind.report(diagnostic('choreographer/missing-joints', [bind.id], `threeCcdIk needs ${side}UpperArm > ${side}LowerArm > ${side}Hand; it passes its input through`));
      return;
    }
    const rig = createRig(sk);
    this.mesh = rig.mesh;
    this.bones = rig.bones;
    this.target = rig.target;
    // The elbow bends about the joint's Y axis in the T-pose (forward, +Z): +Y on the right, -Y on the left.
    const max = params.elbowMaxDeg * DEG;
    const elbow = side === 'right'
      ? { index: lower, rotationMin: new Vector3(-0.6, 0, -0.2), rotationMax: new Vector3(0.6, max, 0.2) }
      : { index: lower, rotationMin: new Vector3(-0.6, -max, -0.2), rotationMax: new Vector3(0.6, 0, 0.2) };
    this.ik = { target: sk.parents.length, effector: hand, links: [elbow, { index: upper }], iteration: params.iterations, blendFactor: 0 };
    this.solver = new CCDIKSolver(rig.mesh, [this.ik]);
    this.chain = Int16Array.from([upper, lower].filter((j) => bind.mask[j] === 1));
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state;
    const rate = this.params.fadeTime > 0 ? frame.dt / this.params.fadeTime : 1;
    s.weight = s.reaching ? Math.min(1, s.weight + rate) : Math.max(0, s.weight - rate);
    const mesh = this.mesh, ik = this.ik, solver = this.solver, target = this.target;
    if (s.weight <= 0 || mesh === null || ik === null || solver === null || target === null) return;
    const bones = this.bones, t = shadow.t, r = shadow.r;
    for (let j = 0; j < bones.length; j++) {
      const b = bones[j];
      b.position.set(t[3 * j], t[3 * j + 1], t[3 * j + 2]);
      b.quaternion.set(r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]);
    }
    // World target into the character's model space (the mesh sits at the model origin).
    const root = frame.root.position, c = Math.cos(frame.root.heading), sn = Math.sin(frame.root.heading);
    const px = s.target[0] - root[0], py = s.target[1] - root[1], pz = s.target[2] - root[2];
    target.position.set(c * px - sn * pz, py, sn * px + c * pz);
    mesh.updateMatrixWorld(true);
    ik.blendFactor = s.weight;
    solver.update();
    const chain = this.chain;
    for (let k = 0; k < chain.length; k++) {
      const j = chain[k], q = bones[j].quaternion;
      r[4 * j] = q.x; r[4 * j + 1] = q.y; r[4 * j + 2] = q.z; r[4 * j + 3] = q.w;
    }
  }

  receive(message: Message): void {
    const s = this.state;
    if (message.type === 'reachFor') {
      const d = (message.data ?? {}) as { target?: unknown };
      const p = d.target;
      if (!isFinite3(p)) {
        this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'reachFor'], 'reachFor needs a finite target [x, y, z]'));
        return;
      }
      s.target[0] = p[0]; s.target[1] = p[1]; s.target[2] = p[2];
      s.reaching = true;
    } else if (message.type === 'stop') {
      s.reaching = false;
    } else {
      this.bind.report(diagnostic('choreographer/unknown-message', [this.bind.id, message.type], `threeCcdIk does not understand "${message.type}"`));
    }
  }

  status(): string {
    return this.state.reaching || this.state.weight > 0 ? 'reaching' : 'idle';
  }
}

/** The three.js CCDIKSolver adapter, registered as "threeCcdIk". Default joints: the full body (it writes one arm). */
export const threeCcdIkType: ChoreographerType<ThreeCcdIkParams> = {
  type: 'threeCcdIk',
  kind: 'transformer',
  paramsSchema: ThreeCcdIkParamsSchema,
  messages: ThreeCcdIkMessages,
  description: 'Reaches an arm toward a point with three.js CCDIKSolver on a SkinnedMesh built from the skeleton.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind) => new ThreeCcdIkAdapter(params, bind),
};
