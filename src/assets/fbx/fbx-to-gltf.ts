/**
 * The FBX scene (fbx-scene.ts) written as an in-memory GLB: its nodes with their rest TRS
 * under one root node that carries the file's unit (metres per file unit), one skin, and
 * one animation per clip with linear samplers. The glTF importer then does what it does
 * for any file (normalization, mapping, baking, resampling): one pipeline for every format.
 * Allocates; runs once per file.
 */
import type { FbxScene } from './fbx-scene.ts';

/** Name of the added root node that holds the unit scale. */
export const FBX_UNIT_NODE = 'fbx-unit-scale';

interface Accessor { bufferView: number; componentType: 5126; count: number; type: 'SCALAR' | 'VEC3' | 'VEC4'; min?: number[]; max?: number[] }

/** Writes float arrays into one binary buffer, 4-byte aligned, with a view and an accessor each. */
class BinaryWriter {
  readonly parts: Float32Array[] = [];
  readonly bufferViews: { buffer: 0; byteOffset: number; byteLength: number }[] = [];
  readonly accessors: Accessor[] = [];
  byteLength = 0;

  add(data: Float32Array, type: Accessor['type'], withRange: boolean): number {
    this.bufferViews.push({ buffer: 0, byteOffset: this.byteLength, byteLength: data.byteLength });
    const width = type === 'SCALAR' ? 1 : type === 'VEC3' ? 3 : 4;
    const accessor: Accessor = { bufferView: this.bufferViews.length - 1, componentType: 5126, count: data.length / width, type };
    if (withRange && data.length > 0) {
      let lo = Infinity, hi = -Infinity;
      for (let i = 0; i < data.length; i++) { if (data[i] < lo) lo = data[i]; if (data[i] > hi) hi = data[i]; }
      accessor.min = [lo];
      accessor.max = [hi];
    }
    this.accessors.push(accessor);
    this.parts.push(data);
    this.byteLength += data.byteLength;
    return this.accessors.length - 1;
  }

  bytes(): Uint8Array {
    const out = new Uint8Array(this.byteLength);
    let o = 0;
    for (const p of this.parts) { out.set(new Uint8Array(p.buffer, p.byteOffset, p.byteLength), o); o += p.byteLength; }
    return out;
  }
}

function unitQuat(r: readonly number[]): number[] {
  const len = Math.hypot(r[0], r[1], r[2], r[3]) || 1;
  return [r[0] / len, r[1] / len, r[2] / len, r[3] / len];
}

/** The glTF document (JSON) and its binary chunk for `scene`, lengths times `metresPerUnit`. */
export function fbxSceneToGltf(scene: FbxScene, metresPerUnit: number): { json: Record<string, unknown>; bin: Uint8Array } {
  const writer = new BinaryWriter();
  const children: number[][] = scene.nodes.map(() => []);
  const roots: number[] = [];
  scene.nodes.forEach((n, i) => { if (n.parent >= 0) children[n.parent].push(i + 1); else roots.push(i + 1); });
  const nodes: Record<string, unknown>[] = [{ name: FBX_UNIT_NODE, scale: [metresPerUnit, metresPerUnit, metresPerUnit], children: roots }];
  scene.nodes.forEach((n, i) => {
    nodes.push({ name: n.name, translation: [...n.t], rotation: unitQuat(n.r), scale: [...n.s], ...(children[i].length > 0 ? { children: children[i] } : {}) });
  });
  const animations = scene.clips.filter((c) => c.tracks.length > 0).map((clip) => {
    const samplers: Record<string, unknown>[] = [], channels: Record<string, unknown>[] = [];
    for (const track of clip.tracks) {
      const input = writer.add(track.times, 'SCALAR', true);
      const output = writer.add(track.values, track.path === 'rotation' ? 'VEC4' : 'VEC3', false);
      samplers.push({ input, output, interpolation: 'LINEAR' });
      channels.push({ sampler: samplers.length - 1, target: { node: track.node + 1, path: track.path } });
    }
    return { name: clip.name, samplers, channels };
  });
  const json: Record<string, unknown> = {
    asset: { version: '2.0', generator: 'adapt-web FBX adapter' },
    scene: 0, scenes: [{ nodes: [0] }], nodes,
    skins: [{ joints: scene.skinJoints.map((j) => j + 1) }],
    ...(animations.length > 0 ? { animations } : {}),
    ...(writer.byteLength > 0 ? { buffers: [{ byteLength: writer.byteLength }], bufferViews: writer.bufferViews, accessors: writer.accessors } : {}),
  };
  return { json, bin: writer.bytes() };
}

/** A GLB container (version 2) holding `json` and `bin`. */
export function toGlbBytes(json: Record<string, unknown>, bin: Uint8Array): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = (text.length + 3) & ~3, binLength = (bin.length + 3) & ~3;
  const total = 12 + 8 + jsonLength + (bin.length > 0 ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + jsonLength);
  if (bin.length > 0) {
    const o = 20 + jsonLength;
    view.setUint32(o, binLength, true);
    view.setUint32(o + 4, 0x004e4942, true);
    out.set(bin, o + 8);
  }
  return out;
}
