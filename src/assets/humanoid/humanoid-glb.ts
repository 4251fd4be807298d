/**
 * Writes a built-in humanoid variant as a GLB through @gltf-transform/core: one node per
 * joint (named by its canonical bone), a skin with the rest pose's inverse bind matrices, one
 * skinned mesh with vertex colours, one material, and one animation per clip.
 *
 * Deterministic: nothing in the file depends on the time or on chance, every list is written
 * in a fixed order (joints in skeleton order, clips in the given order, channels in each
 * clip's joint order, rotation before translation), and every number comes from a float32
 * array or a rounded constant, so the same inputs give the same bytes.
 */
import { Document, WebIO, type Accessor, type Node } from '@gltf-transform/core';
import { bindClip, type ClipDef } from '../../core/clip/index.ts';
import { computeRestInverseBind, type SkeletonDef } from '../../core/skeleton/index.ts';
import { createHumanoidModel, type HumanoidModel } from './humanoid-mesh.ts';
import type { HumanoidVariant } from './variants.ts';

/** `kind` of the GLB's root extras (`extras.adapt`), which also hold the variant definition. */
export const BUILTIN_HUMANOID_KIND = 'adapt-builtin-humanoid';

/** The part of a clip's definition an animation's `extras` keep (beyond its samplers). */
export interface ClipExtras {
  readonly fps: number;
  readonly nFrames: number;
  readonly loop: boolean;
  /** The joints the clip animates (its channels, canonical names). */
  readonly joints: readonly string[];
  readonly events?: ClipDef['events'];
  readonly footContacts?: ClipDef['footContacts'];
  readonly speed?: number;
  readonly velocity?: ClipDef['velocity'];
  readonly turnRate?: number;
}

/** The `extras` a clip's animation carries: its metadata, fields absent when the clip lacks them. */
export function clipExtrasOf(clip: ClipDef): ClipExtras {
  const out: { -readonly [K in keyof ClipExtras]: ClipExtras[K] } = {
    fps: clip.fps, nFrames: clip.nFrames, loop: clip.loop, joints: [...clip.joints],
  };
  if (clip.events !== undefined) out.events = clip.events.map((e) => ({ name: e.name, time: e.time }));
  if (clip.footContacts !== undefined) out.footContacts = clip.footContacts.map((f) => ({ foot: f.foot, start: f.start, end: f.end }));
  if (clip.speed !== undefined) out.speed = clip.speed;
  if (clip.velocity !== undefined) out.velocity = [clip.velocity[0], clip.velocity[1], clip.velocity[2]];
  if (clip.turnRate !== undefined) out.turnRate = clip.turnRate;
  return out;
}

function accessor(doc: Document, name: string, type: 'SCALAR' | 'VEC3' | 'VEC4' | 'MAT4', array: Float32Array | Uint8Array | Uint16Array): Accessor {
  return doc.createAccessor(name).setType(type).setArray(array).setBuffer(doc.getRoot().listBuffers()[0]);
}

/** Joint nodes in skeleton order, parented as the skeleton says, at the rest pose. */
function addJointNodes(doc: Document, skeleton: SkeletonDef): Node[] {
  const nodes: Node[] = [];
  const { restT, restR, parents } = skeleton;
  for (let j = 0; j < parents.length; j++) {
    const node = doc.createNode(skeleton.jointNames[j])
      .setTranslation([restT[3 * j], restT[3 * j + 1], restT[3 * j + 2]])
      .setRotation([restR[4 * j], restR[4 * j + 1], restR[4 * j + 2], restR[4 * j + 3]]);
    if (parents[j] >= 0) nodes[parents[j]].addChild(node);
    nodes.push(node);
  }
  return nodes;
}

/** The skinned body mesh node. */
function addBody(doc: Document, model: HumanoidModel, joints: readonly Node[]): Node {
  const m = model.mesh;
  const ibm = accessor(doc, 'inverseBindMatrices', 'MAT4', computeRestInverseBind(model.skeleton));
  const skin = doc.createSkin('body').setInverseBindMatrices(ibm).setSkeleton(joints[0]);
  for (const node of joints) skin.addJoint(node);
  const material = doc.createMaterial('body')
    .setBaseColorFactor([1, 1, 1, 1]).setMetallicFactor(0).setRoughnessFactor(0.85);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', accessor(doc, 'position', 'VEC3', m.positions))
    .setAttribute('NORMAL', accessor(doc, 'normal', 'VEC3', m.normals))
    .setAttribute('COLOR_0', accessor(doc, 'color', 'VEC3', m.colors))
    .setAttribute('JOINTS_0', accessor(doc, 'joints', 'VEC4', m.joints))
    .setAttribute('WEIGHTS_0', accessor(doc, 'weights', 'VEC4', m.weights))
    .setIndices(accessor(doc, 'indices', 'SCALAR', m.indices))
    .setMaterial(material);
  const mesh = doc.createMesh('body').addPrimitive(primitive);
  return doc.createNode('body').setMesh(mesh).setSkin(skin);
}

/** True when channel `c` of `clip` holds joint `j`'s rest translation in every frame. */
function isRestTranslation(clip: ClipDef, c: number, skeleton: SkeletonDef, j: number): boolean {
  const t = clip.t;
  if (t === undefined) return true;
  const nj = clip.joints.length;
  for (let k = 0; k < clip.nFrames; k++) {
    const o = (k * nj + c) * 3;
    if (t[o] !== skeleton.restT[3 * j] || t[o + 1] !== skeleton.restT[3 * j + 1] || t[o + 2] !== skeleton.restT[3 * j + 2]) return false;
  }
  return true;
}

/**
 * One animation per clip: LINEAR samplers at times k / fps, metadata in `extras`. A
 * translation track equal to the joint's rest offset in every frame is left out (the node's
 * own translation is that offset, so every glTF player poses it the same); rotation tracks
 * are all kept, and `extras.joints` lists every joint the clip animates.
 */
function addAnimations(doc: Document, skeleton: SkeletonDef, joints: readonly Node[], clips: readonly ClipDef[]): void {
  for (const clip of clips) {
    const bound = bindClip(clip, skeleton);
    const nj = clip.joints.length, nf = clip.nFrames;
    const times = new Float32Array(nf);
    for (let k = 0; k < nf; k++) times[k] = k / clip.fps;
    const input = accessor(doc, `${clip.name}/time`, 'SCALAR', times);
    const animation = doc.createAnimation(clip.name).setExtras({ ...clipExtrasOf(clip) });
    for (let c = 0; c < nj; c++) {
      const j = bound.targets[c];
      if (j < 0) continue;
      const tracks: ['rotation' | 'translation', Float32Array, number][] = [['rotation', clip.r, 4]];
      if (clip.t !== undefined && !isRestTranslation(clip, c, skeleton, j)) tracks.push(['translation', clip.t, 3]);
      for (const [path, data, width] of tracks) {
        const values = new Float32Array(nf * width);
        for (let k = 0; k < nf; k++) {
          for (let i = 0; i < width; i++) values[k * width + i] = data[(k * nj + c) * width + i];
        }
        const sampler = doc.createAnimationSampler()
          .setInput(input)
          .setOutput(accessor(doc, `${clip.name}/${clip.joints[c]}/${path}`, width === 4 ? 'VEC4' : 'VEC3', values))
          .setInterpolation('LINEAR');
        const channel = doc.createAnimationChannel().setTargetNode(joints[j]).setTargetPath(path).setSampler(sampler);
        animation.addSampler(sampler).addChannel(channel);
      }
    }
  }
}

/** Builds the glTF document of `model` with `clips` (bind-time; allocates). */
export function createHumanoidDocument(model: HumanoidModel, clips: readonly ClipDef[]): Document {
  const doc = new Document();
  doc.createBuffer('main');
  const v = model.variant;
  doc.getRoot().setExtras({
    adapt: { kind: BUILTIN_HUMANOID_KIND, schemaVersion: 1, variant: JSON.parse(JSON.stringify(v)) as Record<string, unknown> },
  });
  const joints = addJointNodes(doc, model.skeleton);
  const body = addBody(doc, model, joints);
  const scene = doc.createScene(v.id).addChild(joints[0]).addChild(body);
  doc.getRoot().setDefaultScene(scene);
  addAnimations(doc, model.skeleton, joints, clips);
  return doc;
}

/**
 * The GLB of `variant` with one animation per clip in `clips` (clips bind to the variant's
 * skeleton by joint or canonical name; channels whose joint it lacks are left out).
 * Deterministic: the same variant and clips give byte-identical output.
 */
export async function buildHumanoidGlb(variant: HumanoidVariant, clips: readonly ClipDef[]): Promise<Uint8Array> {
  const doc = createHumanoidDocument(createHumanoidModel(variant), clips);
  return new WebIO().writeBinary(doc);
}
