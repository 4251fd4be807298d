// The characters page (characters.html): every built-in variant, loaded from its committed
// GLB and posed through core poses, under a fixed camera; it renders one frame and sets
// `document.body.dataset.ready`. Test poses made here by hand (relaxed, stride, sit, wave)
// check the skinning on their own; `pose=clip:A+B&time=S` samples built-in clips through
// core's sampleClip, `phases=N` shows one variant at N times across the clip, `seat=1` puts
// a 0.45 m stool under each character.
import * as THREE from 'three';
import { bindClip, clipDuration, sampleClip, type ClipDef } from '../src/core/clip/index.ts';
import { qFromAxisAngle, qMultiply } from '../src/core/math/index.ts';
import { createPose, type Pose } from '../src/core/pose/index.ts';
import { computeWorldTransforms, type HumanoidBoneName, type SkeletonDef } from '../src/core/skeleton/index.ts';
import { BUILTIN_VARIANTS, builtinClipsFor, createBuiltinSkeleton } from '../src/assets/index.ts';
import { createViewer, loadCharacterView } from '../src/viewer/index.ts';

const DEG = Math.PI / 180;
/** A hand-made pose: rotations about world axes (T-pose frame), degrees, applied in order. */
type Turn = readonly [HumanoidBoneName, 'x' | 'y' | 'z', number];

const RELAXED: readonly Turn[] = [
  ['leftUpperArm', 'z', -72], ['rightUpperArm', 'z', 72],
  ['leftLowerArm', 'y', -12], ['rightLowerArm', 'y', 12],
  ['leftMiddleProximal', 'z', -15], ['rightMiddleProximal', 'z', 15],
];
const POSES: Record<string, readonly Turn[]> = {
  rest: [],
  relaxed: RELAXED,
  stride: [
    ['leftUpperLeg', 'x', -28], ['leftLowerLeg', 'x', 12], ['leftFoot', 'x', -8],
    ['rightUpperLeg', 'x', 18], ['rightLowerLeg', 'x', 40], ['rightFoot', 'x', 10],
    ['leftUpperArm', 'z', -75], ['leftUpperArm', 'x', 22], ['rightUpperArm', 'z', 75], ['rightUpperArm', 'x', -25],
    ['leftLowerArm', 'y', -25], ['rightLowerArm', 'y', 30],
  ],
  sit: [
    ['leftUpperLeg', 'x', -88], ['rightUpperLeg', 'x', -88], ['leftLowerLeg', 'x', 88], ['rightLowerLeg', 'x', 88],
    ['spine', 'x', 6], ...RELAXED, ['leftLowerArm', 'y', -40], ['rightLowerArm', 'y', 40],
  ],
  wave: [
    ['leftUpperArm', 'z', -72], ['leftLowerArm', 'y', -12],
    ['rightUpperArm', 'z', -20], ['rightLowerArm', 'z', -75], ['rightLowerArm', 'y', -10], ['rightHand', 'z', 10],
    ['head', 'z', -6],
  ],
};

const _q = new Float32Array(4);

/** Writes `turns` (world-axis rotations, which equal local ones on identity rests) into `pose`. */
function applyTurns(skeleton: SkeletonDef, pose: Pose, turns: readonly Turn[]): void {
  for (const [bone, axis, deg] of turns) {
    const j = skeleton.humanoid[bone];
    if (j === undefined) continue;
    qFromAxisAngle(_q, 0, axis === 'x' ? 1 : 0, axis === 'y' ? 1 : 0, axis === 'z' ? 1 : 0, deg * DEG);
    qMultiply(pose.r, 4 * j, _q, 0, pose.r, 4 * j);
  }
}

/**
 * The pose called `name` at `time` seconds: a hand-made one, or `clip:A+B+...`, the named
 * built-in clips sampled in order into one pose (later clips overwrite the joints they own,
 * so `clip:idle+wave` waves over the idle's legs).
 */
function poseFor(skeleton: SkeletonDef, clips: readonly ClipDef[], name: string, time: number): Pose {
  const pose = createPose(skeleton);
  if (name.startsWith('clip:')) {
    for (const clipName of name.slice(5).split(/[+ ]/)) {
      const clip = clips.find((c) => c.name === clipName);
      if (clip === undefined) throw new Error(`no built-in clip ${clipName}`);
      sampleClip(bindClip(clip, skeleton), { time }, pose);
    }
    return pose;
  }
  applyTurns(skeleton, pose, POSES[name] ?? []);
  if (name === 'sit') {
    // seat at knee height: lower the hips by the thigh's length
    const hips = skeleton.humanoid.hips ?? 0;
    const knee = skeleton.humanoid.leftLowerLeg ?? 0;
    pose.t[3 * hips + 1] -= -skeleton.restT[3 * knee + 1] * 0.98;
    pose.t[3 * hips + 2] -= 0.1;
  }
  return pose;
}

/** A 0.45 m stool under the hips of a posed character (for sitting clips). */
function addSeat(scene: THREE.Scene, skeleton: SkeletonDef, pose: Pose, x: number, z: number): void {
  const n = skeleton.parents.length;
  const worldT = new Float32Array(3 * n), worldR = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, pose.t, pose.r, worldT, worldR);
  const hips = 3 * (skeleton.humanoid.hips ?? 0);
  const seat = new THREE.Mesh(new THREE.BoxGeometry(0.46, 0.45, 0.42), new THREE.MeshStandardMaterial({ color: 0x8a7660, roughness: 0.9 }));
  seat.position.set(x + worldT[hips], 0.225, z + worldT[hips + 2] - 0.02);
  seat.castShadow = true;
  seat.receiveShadow = true;
  scene.add(seat);
}

const CAMERAS: Record<string, { pos: [number, number, number]; at: [number, number, number]; fov: number }> = {
  full: { pos: [1.2, 1.25, 9.5], at: [0, 0.86, 0], fov: 17 },
  head: { pos: [0.25, 1.66, 0.75], at: [0, 1.6, 0], fov: 30 },
  hand: { pos: [0.75, 1.55, 0.55], at: [0.75, 1.4, 0], fov: 30 },
  foot: { pos: [0.45, 0.35, 0.8], at: [0.09, 0.05, 0.05], fov: 30 },
  torso: { pos: [0.55, 1.45, 2.1], at: [0, 1.22, 0], fov: 34 },
  hips: { pos: [0.3, 1.0, 2.0], at: [0, 0.92, 0], fov: 30 },
  side: { pos: [3.6, 1.1, 0.2], at: [0, 0.88, 0], fov: 34 },
  wide: { pos: [1.5, 1.3, 15], at: [0, 0.92, 0], fov: 14 },
  strip: { pos: [6.5, 1.0, 0.4], at: [0, 0.8, 0], fov: 30 },
  quarter: { pos: [3.6, 1.45, 5.4], at: [0, 0.62, -0.25], fov: 30 },
  back: { pos: [-0.8, 1.3, -3.6], at: [0, 0.88, 0], fov: 34 },
};

async function main(): Promise<void> {
  const q = new URLSearchParams(window.location.search);
  const width = Number(q.get('w') ?? 1200), height = Number(q.get('h') ?? 480);
  const poseName = q.get('pose') ?? 'relaxed';
  const time = Number(q.get('time') ?? 0);
  const only = q.get('only');
  const cam = CAMERAS[q.get('view') ?? 'full'] ?? CAMERAS.full;
  const canvas = document.getElementById('viewer') as HTMLCanvasElement;
  canvas.width = width; canvas.height = height;
  canvas.style.width = `${width}px`; canvas.style.height = `${height}px`;
  const viewer = createViewer(canvas, { width, height });
  viewer.camera.fov = cam.fov;
  viewer.camera.updateProjectionMatrix();
  const variants = BUILTIN_VARIANTS.filter((v) => only === null || v.id === only);
  // a single character is framed at its own size (the cameras are set for 1.75 m)
  const k = only !== null && variants.length === 1 ? variants[0].height / 1.75 : 1;
  viewer.camera.position.set(cam.pos[0] * k, cam.pos[1] * k, cam.pos[2] * k);
  viewer.camera.lookAt(cam.at[0] * k, cam.at[1] * k, cam.at[2] * k);
  // the viewer's fog is set for its own camera; start it beyond the characters here
  const fog = viewer.scene.fog as THREE.Fog;
  fog.near = viewer.camera.position.length() + 2;
  fog.far = fog.near + 10;
  // phases=N: one variant N times along its walking direction, at N times across the clip
  const phases = Number(q.get('phases') ?? 0);
  const copies = phases > 0 ? phases : variants.length;
  const spacing = Number(q.get('spacing') ?? (poseName === 'rest' ? 1.9 : 0.78));
  for (let i = 0; i < copies; i++) {
    const v = variants[phases > 0 ? 0 : i];
    const skeleton = createBuiltinSkeleton({ height: v.height, build: v.build, headRatio: v.headRatio });
    const clips = poseName.startsWith('clip:') ? builtinClipsFor(skeleton) : [];
    const first = clips.find((c) => c.name === poseName.slice(5).split(/[+ ]/)[0]);
    const at = phases > 0 && first !== undefined ? (clipDuration(first) * i) / phases : time;
    const view = await loadCharacterView(`/assets/characters/${v.id}.glb`, skeleton);
    const pose = poseFor(skeleton, clips, poseName, at);
    view.setPose(pose.t, pose.r);
    const offset = (i - (copies - 1) / 2) * spacing;
    const [x, z] = phases > 0 ? [0, -offset] : [offset, 0];
    view.object.position.set(x, 0, z);
    viewer.scene.add(view.object);
    if (q.get('seat') === '1') addSeat(viewer.scene, skeleton, pose, x, z);
  }
  viewer.render();
  document.body.dataset.ready = '1';
}

main().catch((error: unknown) => {
  document.body.dataset.error = String(error);
  console.error(error);
});
