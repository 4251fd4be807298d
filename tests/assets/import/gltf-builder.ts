/**
 * Builds small glTF files in memory for import tests: nodes, skins, animations and
 * extensions in, GLB bytes or glTF JSON text (one embedded data: buffer) out. Also a
 * reference humanoid as glTF nodes under any joint names, units, up axis and root scale.
 */
import { createReferenceHumanoid, type HumanoidBoneName } from '../../../src/core/skeleton/index.ts';

/** A node of the file being built. */
export interface NodeSpec {
  name?: string;
  children?: number[];
  t?: readonly number[];
  r?: readonly number[];
  s?: readonly number[];
  matrix?: readonly number[];
  mesh?: boolean;
}

/** A channel: keyframe times and flat values (CUBICSPLINE: in-tangent, value, out-tangent per key). */
export interface ChannelSpec {
  node: number;
  path: 'translation' | 'rotation' | 'scale' | 'weights';
  times: readonly number[];
  values: readonly number[];
  interpolation?: 'LINEAR' | 'STEP' | 'CUBICSPLINE';
}

/** The whole file. */
export interface GltfSpec {
  nodes: NodeSpec[];
  skins?: number[][];
  animations?: { name?: string; channels: ChannelSpec[] }[];
  extensions?: Record<string, unknown>;
  extensionsUsed?: string[];
}

/** Serializes a spec into glTF JSON plus one binary buffer of float32 accessors. */
export function buildGltf(spec: GltfSpec): { json: Record<string, unknown>; bin: Uint8Array } {
  const floats: number[] = [];
  const accessors: Record<string, unknown>[] = [];
  const views: Record<string, unknown>[] = [];
  const addAccessor = (values: readonly number[], type: string): number => {
    const byteOffset = floats.length * 4;
    floats.push(...values);
    views.push({ buffer: 0, byteOffset, byteLength: values.length * 4 });
    const size = { SCALAR: 1, VEC3: 3, VEC4: 4 }[type] ?? 1;
    const acc: Record<string, unknown> = { bufferView: views.length - 1, componentType: 5126, count: values.length / size, type };
    if (type === 'SCALAR') { acc.min = [Math.min(...values)]; acc.max = [Math.max(...values)]; }
    accessors.push(acc);
    return accessors.length - 1;
  };
  const nodes = spec.nodes.map((n) => {
    const out: Record<string, unknown> = {};
    if (n.name !== undefined) out.name = n.name;
    if (n.children?.length) out.children = n.children;
    if (n.t) out.translation = [...n.t];
    if (n.r) out.rotation = [...n.r];
    if (n.s) out.scale = [...n.s];
    if (n.matrix) out.matrix = [...n.matrix];
    if (n.mesh) out.mesh = 0;
    return out;
  });
  const animations = (spec.animations ?? []).map((a) => {
    const samplers: Record<string, unknown>[] = [];
    const channels = a.channels.map((c, i) => {
      const size = c.path === 'rotation' ? 'VEC4' : c.path === 'weights' ? 'SCALAR' : 'VEC3';
      samplers.push({ input: addAccessor(c.times, 'SCALAR'), output: addAccessor(c.values, size), interpolation: c.interpolation ?? 'LINEAR' });
      return { sampler: i, target: { node: c.node, path: c.path } };
    });
    return { ...(a.name !== undefined ? { name: a.name } : {}), samplers, channels };
  });
  const roots = spec.nodes.map((_, i) => i).filter((i) => !spec.nodes.some((n) => n.children?.includes(i)));
  const bin = new Uint8Array(new Float32Array(floats).buffer);
  const json: Record<string, unknown> = {
    asset: { version: '2.0', generator: 'adapt-web tests' },
    scene: 0, scenes: [{ nodes: roots }], nodes,
    ...(spec.skins ? { skins: spec.skins.map((joints) => ({ joints })) } : {}),
    ...(animations.length ? { animations } : {}),
    ...(floats.length ? { accessors, bufferViews: views, buffers: [{ byteLength: bin.byteLength }] } : {}),
    ...(spec.extensions ? { extensions: spec.extensions } : {}),
    ...(spec.extensionsUsed ? { extensionsUsed: spec.extensionsUsed } : {}),
  };
  return { json, bin };
}

/** GLB bytes for a spec (JSON chunk padded with spaces, BIN chunk with zeros). */
export function toGlb(spec: GltfSpec): Uint8Array {
  const { json, bin } = buildGltf(spec);
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLen = Math.ceil(text.length / 4) * 4, binLen = Math.ceil(bin.length / 4) * 4;
  const total = 12 + 8 + jsonLen + (binLen > 0 ? 8 + binLen : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); view.setUint32(4, 2, true); view.setUint32(8, total, true);
  view.setUint32(12, jsonLen, true); view.setUint32(16, 0x4e4f534a, true);
  out.fill(0x20, 20, 20 + jsonLen);
  out.set(text, 20);
  if (binLen > 0) {
    view.setUint32(20 + jsonLen, binLen, true); view.setUint32(24 + jsonLen, 0x004e4942, true);
    out.set(bin, 28 + jsonLen);
  }
  return out;
}

/** glTF JSON text (UTF-8 bytes) with the buffer embedded as a base64 data: URI. */
export function toGltfJson(spec: GltfSpec): Uint8Array {
  const { json, bin } = buildGltf(spec);
  if (bin.length > 0) {
    (json.buffers as Record<string, unknown>[])[0].uri = `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}`;
  }
  return new TextEncoder().encode(JSON.stringify(json));
}

/** Options for {@link humanoidSpec}. */
export interface HumanoidSpecOptions {
  /** Joint name per canonical bone; bones left out keep their canonical name. */
  names?: Partial<Record<HumanoidBoneName, string>>;
  /** File units per metre inside the skeleton (100: centimetres). Default 1. */
  unitsPerMetre?: number;
  /** Quaternion applied to the skeleton's positions (its own frame); default identity. */
  frame?: readonly [number, number, number, number];
  /** Parent node above the root joint: its TRS (it undoes `frame` and units when set so). */
  armature?: { r?: readonly number[]; s?: readonly number[] };
  /** Standing height in metres. Default 1.75. */
  height?: number;
  /** Rotation (x y z w) of both upper arms in their rest, e.g. to make an A-pose. */
  leftArmR?: readonly number[];
  rightArmR?: readonly number[];
}

function rotate(q: readonly number[], v: readonly number[]): number[] {
  const [qx, qy, qz, qw] = q;
  const tx = 2 * (qy * v[2] - qz * v[1]), ty = 2 * (qz * v[0] - qx * v[2]), tz = 2 * (qx * v[1] - qy * v[0]);
  return [v[0] + qw * tx + qy * tz - qz * ty, v[1] + qw * ty + qz * tx - qx * tz, v[2] + qw * tz + qx * ty - qy * tx];
}

/**
 * The 32-joint reference humanoid as glTF nodes (node 0: the armature when given, then the
 * joints in skeleton order), skinned. `jointNode(bone)` gives a bone's node index.
 */
export function humanoidSpec(options: HumanoidSpecOptions = {}): { spec: GltfSpec; jointNode: (bone: HumanoidBoneName) => number } {
  const ref = createReferenceHumanoid({ height: options.height ?? 1.75 });
  const k = options.unitsPerMetre ?? 1;
  const frame = options.frame ?? [0, 0, 0, 1];
  const base = options.armature ? 1 : 0;
  const nodes: NodeSpec[] = [];
  if (options.armature) nodes.push({ name: 'Armature', children: [], r: options.armature.r, s: options.armature.s });
  const n = ref.jointNames.length;
  for (let j = 0; j < n; j++) {
    const bone = ref.jointNames[j] as HumanoidBoneName;
    let t = [ref.restT[3 * j] * k, ref.restT[3 * j + 1] * k, ref.restT[3 * j + 2] * k];
    if (ref.parents[j] < 0) t = rotate(frame, t);
    const node: NodeSpec = { name: options.names?.[bone] ?? bone, children: [], t };
    if (ref.parents[j] < 0 && frame[3] !== 1) node.r = [...frame];
    if (bone === 'leftUpperArm' && options.leftArmR) node.r = [...options.leftArmR];
    if (bone === 'rightUpperArm' && options.rightArmR) node.r = [...options.rightArmR];
    nodes.push(node);
  }
  for (let j = 0; j < n; j++) {
    const p = ref.parents[j];
    if (p >= 0) nodes[base + p].children?.push(base + j);
    else if (options.armature) nodes[0].children?.push(base + j);
  }
  const joints = Array.from({ length: n }, (_, j) => base + j);
  nodes.push({ name: 'Body', mesh: true });
  return { spec: { nodes, skins: [joints] }, jointNode: (bone) => base + ref.jointNames.indexOf(bone) };
}
