/**
 * A test fixture generator for FBX import: an FBX 7.4 file (ASCII or binary) with a Mixamo-style
 * skinned rig (hips to head top, shoulders, arms, a middle finger, legs, feet, toes) in
 * centimetres, T-pose, Y up, facing +Z, a small skinned mesh (a triangle per clustered bone,
 * each with a cluster of weight 1), a bind pose and one animation stack (`mixamo.com`, as
 * Mixamo names it) of a walk in place: hips bob, legs swing, knees bend, arms swing.
 * Deterministic bytes; there is no FBX among the shared fixtures, so the tests make their own.
 */
import { arrD, arrF, arrI, arrL, D, I, L, N, P, rec, S, toAsciiFbx, toBinaryFbx, type FbxProp, type FbxRecord } from './fbx-records.ts';

/** Options for {@link makeMixamoFbx}. */
export interface MixamoFbxOptions {
  /** Bone name prefix: 'mixamorig:' (Mixamo's), 'mixamorig' (flattened) or '' (none). Default 'mixamorig:'. */
  prefix?: string;
  /** GlobalSettings UnitScaleFactor (cm per unit); null leaves it out. Default 1 (centimetres). */
  unitScaleFactor?: number | null;
  /** Lcl Scaling of an `Armature` null above the hips (Blender's 0.01 export); absent without it. */
  armatureScale?: number;
  /** Include the skinned mesh (Geometry, Skin, Clusters, BindPose). Default true. */
  skin?: boolean;
  /** Include the animation. Default true. */
  animation?: boolean;
  /** Animation length, seconds (30 keys a second). Default 1. */
  durationS?: number;
  /** A material with an embedded PNG texture on the mesh (needs `skin`). Default false. */
  texture?: boolean;
  /** 'ascii' (default) or 'binary' (as Mixamo downloads are). */
  format?: 'ascii' | 'binary';
}

/** A 1x1 PNG for the embedded texture. */
const PNG_1X1 = Uint8Array.from(atob('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg=='), (c) => c.charCodeAt(0));

/** One bone: name (without prefix), parent (null: the root), local offset in cm, clustered. */
type BoneRow = readonly [string, string | null, readonly [number, number, number], boolean];

const SPINE: BoneRow[] = [
  ['Hips', null, [0, 96, 0], true], ['Spine', 'Hips', [0, 10, 0], true], ['Spine1', 'Spine', [0, 12, 0], true],
  ['Spine2', 'Spine1', [0, 13, 0], true], ['Neck', 'Spine2', [0, 15, 0], true], ['Head', 'Neck', [0, 9, 1], true],
  ['HeadTop_End', 'Head', [0, 20, 0], false],
];
const LEFT: BoneRow[] = [
  ['LeftShoulder', 'Spine2', [6, 11, 0], true], ['LeftArm', 'LeftShoulder', [12, 0, 0], true], ['LeftForeArm', 'LeftArm', [27, 0, 0], true],
  ['LeftHand', 'LeftForeArm', [25, 0, 0], true], ['LeftHandMiddle1', 'LeftHand', [9, 0, 0], true], ['LeftHandMiddle2', 'LeftHandMiddle1', [4, 0, 0], true],
  ['LeftUpLeg', 'Hips', [9, -6, 0], true], ['LeftLeg', 'LeftUpLeg', [0, -42, 0], true], ['LeftFoot', 'LeftLeg', [0, -40, 0], true],
  ['LeftToeBase', 'LeftFoot', [0, -6, 12], true], ['LeftToe_End', 'LeftToeBase', [0, 0, 8], false],
];

/** The rig's bones, parents first: spine, left side, right side (mirrored). */
export function mixamoBones(): BoneRow[] {
  const right = LEFT.map(([n, p, t, c]) => [n.replace('Left', 'Right'), p?.replace('Left', 'Right') ?? null, [-t[0], t[1], t[2]], c] as BoneRow);
  return [...SPINE, ...LEFT, ...right];
}

/** The standing height of the rig, cm: from the floor (y = 0) to the head top. */
export const MIXAMO_HEIGHT_CM = 175;
/** Hips rest height, cm, and the walk's bob (peak to peak), cm. */
export const MIXAMO_HIPS_CM = 96;
export const MIXAMO_BOB_CM = 3;
/** Thigh swing amplitude of the walk, degrees (LeftUpLeg about X, RightUpLeg opposite). */
export const MIXAMO_SWING_DEG = 25;

const TICKS_PER_S = 46186158000;

/** One animated channel: bone, property ('T' or 'R'), and its value per axis at time t (cm or degrees). */
interface Channel { bone: string; prop: 'T' | 'R'; at: (t: number) => [number, number, number] }

function walkChannels(duration: number): Channel[] {
  const w = (2 * Math.PI) / duration;
  const swing = (t: number, phase: number): number => MIXAMO_SWING_DEG * Math.sin(w * t + phase);
  const knee = (t: number, phase: number): number => 35 * Math.max(0, Math.sin(w * t + phase + Math.PI / 2));
  return [
    { bone: 'Hips', prop: 'T', at: (t) => [0, MIXAMO_HIPS_CM - (MIXAMO_BOB_CM / 2) * (1 - Math.cos(2 * w * t)), 0] },
    { bone: 'Hips', prop: 'R', at: (t) => [0, 5 * Math.sin(w * t), 0] },
    { bone: 'LeftUpLeg', prop: 'R', at: (t) => [-swing(t, 0), 0, 0] },
    { bone: 'RightUpLeg', prop: 'R', at: (t) => [-swing(t, Math.PI), 0, 0] },
    { bone: 'LeftLeg', prop: 'R', at: (t) => [knee(t, 0), 0, 0] },
    { bone: 'RightLeg', prop: 'R', at: (t) => [knee(t, Math.PI), 0, 0] },
    { bone: 'LeftArm', prop: 'R', at: (t) => [swing(t, 0) * 0.6, 0, -70] },
    { bone: 'RightArm', prop: 'R', at: (t) => [swing(t, Math.PI) * 0.6, 0, 70] },
    { bone: 'Spine', prop: 'R', at: (t) => [3, -3 * Math.sin(w * t), 0] },
  ];
}

const vec = (v: readonly number[]): FbxProp[] => v.map(D);
const oo = (child: number, parent: number): FbxRecord => rec('C', [S('OO'), L(child), L(parent)]);
const op = (child: number, parent: number, prop: string): FbxRecord => rec('C', [S('OP'), L(child), L(parent), S(prop)]);

/** What the generator fills in: object records, connections, and fresh ids. */
interface Scene { objects: FbxRecord[]; connections: FbxRecord[]; id: () => number }

/** The FBX records of the rig (see the module comment); `makeMixamoFbx` encodes them. */
export function mixamoFbxRecords(options: MixamoFbxOptions = {}): FbxRecord[] {
  const prefix = options.prefix ?? 'mixamorig:';
  const usf = options.unitScaleFactor === undefined ? 1 : options.unitScaleFactor;
  const withSkin = options.skin ?? true, withAnim = options.animation ?? true, duration = options.durationS ?? 1;
  const bones = mixamoBones();
  let nextId = 1000;
  const scene: Scene = { objects: [], connections: [], id: () => nextId++ };
  const boneId = new Map<string, number>();
  for (const [name] of bones) boneId.set(name, scene.id());
  const world = new Map<string, [number, number, number]>();
  for (const [name, parent, t] of bones) {
    const p = parent ? (world.get(parent) as [number, number, number]) : [0, 0, 0];
    world.set(name, [p[0] + t[0], p[1] + t[1], p[2] + t[2]]);
  }
  const armatureId = options.armatureScale !== undefined ? scene.id() : 0;
  if (armatureId) {
    const k = options.armatureScale as number;
    scene.objects.push(rec('Model', [L(armatureId), N('Model', 'Armature'), S('Null')], [rec('Version', [I(232)]),
      rec('Properties70', [], [P('Lcl Scaling', 'Lcl Scaling', '', 'A', ...vec([k, k, k]))])]));
    scene.connections.push(oo(armatureId, 0));
  }
  for (const [name, parent, t] of bones) {
    scene.objects.push(rec('Model', [L(boneId.get(name) as number), N('Model', `${prefix}${name}`), S('LimbNode')], [rec('Version', [I(232)]),
      rec('Properties70', [], [P('Lcl Translation', 'Lcl Translation', '', 'A', ...vec(t))])]));
    scene.connections.push(oo(boneId.get(name) as number, parent ? (boneId.get(parent) as number) : armatureId));
  }
  if (withSkin) {
    const mesh = writeSkin(scene, bones, world, boneId, armatureId, options.armatureScale ?? 1);
    if (options.texture) writeTexture(scene, mesh);
  }
  if (withAnim) writeAnimation(scene, walkChannels(duration), duration, boneId);
  const globals = [P('UpAxis', 'int', 'Integer', '', I(1)), P('UpAxisSign', 'int', 'Integer', '', I(1)), P('FrontAxis', 'int', 'Integer', '', I(2)), P('CoordAxis', 'int', 'Integer', '', I(0))];
  if (usf !== null) globals.push(P('UnitScaleFactor', 'double', 'Number', '', D(usf)));
  return [
    rec('FBXHeaderExtension', [], [rec('FBXHeaderVersion', [I(1003)]), rec('FBXVersion', [I(7400)]), rec('Creator', [S('adapt-web test fixture')])]),
    rec('GlobalSettings', [], [rec('Version', [I(1000)]), rec('Properties70', [], globals)]),
    rec('Objects', [], scene.objects),
    rec('Connections', [], scene.connections),
  ];
}

/** The rig as an FBX file: its bytes (and, for ASCII, its text). */
export function makeMixamoFbx(options: MixamoFbxOptions = {}): { text: string; bytes: Uint8Array } {
  const records = mixamoFbxRecords(options);
  if (options.format === 'binary') return { text: '', bytes: toBinaryFbx(records) };
  const text = toAsciiFbx(records, 'generated by tests/assets/fbx/fbx-fixture.ts');
  return { text, bytes: new TextEncoder().encode(text) };
}

function translation(x: number, y: number, z: number, s = 1): number[] {
  return [s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, x * s, y * s, z * s, 1];
}

/** A material on the mesh model with a diffuse texture whose image is embedded (a Video with Content). */
function writeTexture(scene: Scene, mesh: number): void {
  const material = scene.id(), texture = scene.id(), video = scene.id();
  scene.objects.push(rec('Material', [L(material), N('Material', 'skin'), S('')], [rec('Version', [I(102)]), rec('ShadingModel', [S('phong')]), rec('Properties70', [], [])]));
  scene.objects.push(rec('Video', [L(video), N('Video', 'skin'), S('Clip')], [rec('Type', [S('Clip')]), rec('FileName', [S('skin.png')]), rec('RelativeFilename', [S('skin.png')]), rec('Content', [{ kind: 'R', value: PNG_1X1 }])]));
  scene.objects.push(rec('Texture', [L(texture), N('Texture', 'skin'), S('')], [rec('Type', [S('TextureVideoClip')]), rec('FileName', [S('skin.png')]), rec('RelativeFilename', [S('skin.png')])]));
  scene.connections.push(oo(material, mesh), oo(video, texture), op(texture, material, 'DiffuseColor'));
}

/** A mesh of one triangle per clustered bone, a skin, a cluster per bone and a bind pose; gives the mesh model's id. */
function writeSkin(scene: Scene, bones: BoneRow[], world: Map<string, [number, number, number]>, boneId: Map<string, number>, armatureId: number, scale: number): number {
  const clustered = bones.filter((b) => b[3]);
  const vertices: number[] = [], polygons: number[] = [];
  clustered.forEach(([name], i) => {
    const [x, y, z] = world.get(name) as [number, number, number];
    vertices.push(x, y, z + 2, x + 2, y, z + 2, x, y + 2, z + 2);
    polygons.push(3 * i, 3 * i + 1, -(3 * i + 2) - 1);
  });
  const geo = scene.id(), mesh = scene.id(), skin = scene.id(), pose = scene.id();
  scene.objects.push(rec('Geometry', [L(geo), N('Geometry', 'Body'), S('Mesh')], [rec('Vertices', [arrD(vertices)]), rec('PolygonVertexIndex', [arrI(polygons)]), rec('GeometryVersion', [I(124)])]));
  scene.objects.push(rec('Model', [L(mesh), N('Model', 'Body'), S('Mesh')], [rec('Version', [I(232)]), rec('Properties70', [], [])]));
  scene.objects.push(rec('Deformer', [L(skin), N('Deformer', ''), S('Skin')], [rec('Version', [I(101)]), rec('Link_DeformAcuracy', [D(50)])]));
  scene.connections.push(oo(mesh, armatureId), oo(geo, mesh), oo(skin, geo));
  const poseNodes: FbxRecord[] = [];
  clustered.forEach(([name], i) => {
    const [x, y, z] = world.get(name) as [number, number, number];
    const cluster = scene.id();
    const link = translation(x, y, z, scale);
    scene.objects.push(rec('Deformer', [L(cluster), N('SubDeformer', ''), S('Cluster')], [rec('Version', [I(100)]), rec('UserData', [S(''), S('')]),
      rec('Indexes', [arrI([3 * i, 3 * i + 1, 3 * i + 2])]), rec('Weights', [arrD([1, 1, 1])]),
      rec('Transform', [arrD(translation(-x, -y, -z))]), rec('TransformLink', [arrD(link)])]));
    scene.connections.push(oo(cluster, skin), oo(boneId.get(name) as number, cluster));
    poseNodes.push(rec('PoseNode', [], [rec('Node', [L(boneId.get(name) as number)]), rec('Matrix', [arrD(link)])]));
  });
  scene.objects.push(rec('Pose', [L(pose), N('Pose', 'BIND_POSES'), S('BindPose')], [rec('Type', [S('BindPose')]), rec('Version', [I(100)]), rec('NbPoseNodes', [I(clustered.length)]), ...poseNodes]));
  return mesh;
}

/** One stack `mixamo.com`, one layer, a curve node per channel, a curve per axis, 30 keys a second. */
function writeAnimation(scene: Scene, channels: Channel[], duration: number, boneId: Map<string, number>): void {
  const nKeys = Math.round(duration * 30) + 1;
  const times = Array.from({ length: nKeys }, (_, k) => Math.round(((k * duration) / (nKeys - 1)) * TICKS_PER_S));
  const stack = scene.id(), layer = scene.id();
  scene.objects.push(rec('AnimationStack', [L(stack), N('AnimStack', 'mixamo.com'), S('')], [rec('Properties70', [], [
    P('LocalStop', 'KTime', 'Time', '', L(times[nKeys - 1])), P('ReferenceStop', 'KTime', 'Time', '', L(times[nKeys - 1]))])]));
  scene.objects.push(rec('AnimationLayer', [L(layer), N('AnimLayer', 'BaseLayer'), S('')], []));
  scene.connections.push(oo(layer, stack));
  for (const ch of channels) {
    const node = scene.id();
    const first = ch.at(0);
    scene.objects.push(rec('AnimationCurveNode', [L(node), N('AnimCurveNode', ch.prop), S('')], [rec('Properties70', [], ['X', 'Y', 'Z'].map((a, i) => P(`d|${a}`, 'Number', '', 'A', D(first[i]))))]));
    scene.connections.push(oo(node, layer), op(node, boneId.get(ch.bone) as number, ch.prop === 'T' ? 'Lcl Translation' : 'Lcl Rotation'));
    ['X', 'Y', 'Z'].forEach((axis, a) => {
      const curve = scene.id();
      const values = Array.from({ length: nKeys }, (_, k) => ch.at((k * duration) / (nKeys - 1))[a]);
      scene.objects.push(rec('AnimationCurve', [L(curve), N('AnimCurve', ''), S('')], [rec('Default', [D(values[0])]), rec('KeyVer', [I(4008)]),
        rec('KeyTime', [arrL(times)]), rec('KeyValueFloat', [arrF(values)])]));
      scene.connections.push(op(curve, node, `d|${axis}`));
    });
  }
}
