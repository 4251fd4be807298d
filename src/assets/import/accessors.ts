/**
 * glTF accessors to float arrays, with every offset checked against its buffer: byte stride,
 * normalized integers (glTF 2.0 section 3.11) and sparse substitution. Import reads only
 * animation keyframes this way, so the result is always floats.
 */
import type { GLTF } from '@gltf-transform/core';
import type { GltfContainer } from './gltf-container.ts';

/** An accessor read into floats: `count` elements of `size` components each. */
export interface FloatAccessor {
  readonly data: Float32Array;
  readonly count: number;
  readonly size: number;
}

/** The accessor, or a message saying why it cannot be read. */
export type AccessorRead = { ok: true; value: FloatAccessor } | { ok: false; message: string };

const TYPE_SIZE: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
/** componentType -> [bytes, reader, normalization divisor]. */
const COMPONENTS: Readonly<Record<number, readonly [number, (v: DataView, at: number) => number, number]>> = {
  5120: [1, (v, at) => v.getInt8(at), 127],
  5121: [1, (v, at) => v.getUint8(at), 255],
  5122: [2, (v, at) => v.getInt16(at, true), 32767],
  5123: [2, (v, at) => v.getUint16(at, true), 65535],
  5125: [4, (v, at) => v.getUint32(at, true), 4294967295],
  5126: [4, (v, at) => v.getFloat32(at, true), 1],
};

/** The largest accessor import reads, in elements (keeps mutated counts from allocating GBs). */
const MAX_COUNT = 1 << 24;
/** The largest accessor without a buffer view (all zeros, perhaps sparse) import makes. */
const MAX_ZERO_COUNT = 1 << 20;

function isIndex(v: unknown, length: number): v is number {
  return typeof v === 'number' && Number.isInteger(v) && v >= 0 && v < length;
}

/** A DataView over a buffer view's bytes, or a message. */
function bufferViewBytes(c: GltfContainer, viewIndex: unknown): { view: DataView; stride: number } | string {
  const views = c.json.bufferViews ?? [];
  if (!isIndex(viewIndex, views.length)) return `bufferView ${String(viewIndex)} does not exist`;
  const bv = views[viewIndex] as GLTF.IBufferView;
  if (!bv || typeof bv !== 'object') return `bufferViews[${viewIndex}] is not an object`;
  const buffers = c.buffers;
  if (!isIndex(bv.buffer, buffers.length)) return `bufferViews[${viewIndex}] names buffer ${String(bv.buffer)}, which does not exist`;
  const buf = buffers[bv.buffer];
  if (!buf) return `buffer ${bv.buffer} has no data`;
  const offset = bv.byteOffset ?? 0;
  const length = bv.byteLength;
  if (!Number.isInteger(offset) || offset < 0 || !Number.isInteger(length) || length < 0 || offset + length > buf.byteLength) {
    return `bufferViews[${viewIndex}] (offset ${String(offset)}, length ${String(length)}) lies outside its ${buf.byteLength}-byte buffer`;
  }
  const stride = bv.byteStride ?? 0;
  if (!Number.isInteger(stride) || stride < 0 || stride > 252) return `bufferViews[${viewIndex}] has an invalid byteStride`;
  return { view: new DataView(buf.buffer, buf.byteOffset + offset, length), stride };
}

/** Reads `count` elements of `size` components of `componentType` from `view` at `byteOffset`. */
function readElements(
  out: Float32Array, outAt: number, view: DataView, byteOffset: number, stride: number,
  count: number, size: number, componentType: number, normalized: boolean,
): string | null {
  const comp = COMPONENTS[componentType];
  if (!comp) return `component type ${componentType} is not supported`;
  const [bytes, read, divisor] = comp;
  const elementBytes = bytes * size;
  const step = stride > 0 ? stride : elementBytes;
  if (count > 0 && byteOffset + (count - 1) * step + elementBytes > view.byteLength) {
    return `${count} elements at offset ${byteOffset} run past the end of the ${view.byteLength}-byte buffer view`;
  }
  const scale = normalized && componentType !== 5126 ? divisor : 1;
  const signed = componentType === 5120 || componentType === 5122;
  for (let i = 0; i < count; i++) {
    const base = byteOffset + i * step;
    for (let k = 0; k < size; k++) {
      let v = read(view, base + k * bytes);
      if (scale !== 1) v = signed ? Math.max(v / scale, -1) : v / scale;
      out[outAt + i * size + k] = v;
    }
  }
  return null;
}

/** Reads accessor `index` into floats. Never throws. */
export function readFloatAccessor(c: GltfContainer, index: unknown): AccessorRead {
  const accessors = c.json.accessors ?? [];
  if (!isIndex(index, accessors.length)) return { ok: false, message: `accessor ${String(index)} does not exist` };
  const acc = accessors[index] as GLTF.IAccessor;
  if (!acc || typeof acc !== 'object') return { ok: false, message: `accessors[${index}] is not an object` };
  const size = TYPE_SIZE[acc.type as string];
  if (!size) return { ok: false, message: `accessors[${index}] has unknown type ${String(acc.type)}` };
  const count = acc.count;
  if (!Number.isInteger(count) || count < 0 || count > MAX_COUNT) return { ok: false, message: `accessors[${index}] has an invalid count ${String(count)}` };
  const normalized = acc.normalized === true;
  let data: Float32Array;
  if (acc.bufferView !== undefined) {
    const bv = bufferViewBytes(c, acc.bufferView);
    if (typeof bv === 'string') return { ok: false, message: `accessors[${index}]: ${bv}` };
    const offset = acc.byteOffset ?? 0;
    if (!Number.isInteger(offset) || offset < 0) return { ok: false, message: `accessors[${index}] has an invalid byteOffset` };
    // bounds before allocation: a mutated count must not allocate what the buffer cannot hold
    const comp = COMPONENTS[acc.componentType];
    if (!comp) return { ok: false, message: `accessors[${index}] has component type ${String(acc.componentType)}` };
    const step = bv.stride > 0 ? bv.stride : comp[0] * size;
    if (count > 0 && offset + (count - 1) * step + comp[0] * size > bv.view.byteLength) {
      return { ok: false, message: `accessors[${index}]: ${count} elements at offset ${offset} run past the end of the ${bv.view.byteLength}-byte buffer view` };
    }
    data = new Float32Array(count * size);
    const err = readElements(data, 0, bv.view, offset, bv.stride, count, size, acc.componentType, normalized);
    if (err) return { ok: false, message: `accessors[${index}]: ${err}` };
  } else {
    if (count > MAX_ZERO_COUNT) return { ok: false, message: `accessors[${index}] has no buffer view and ${count} elements` };
    data = new Float32Array(count * size);
  }
  const sparse = acc.sparse;
  if (sparse !== undefined) {
    const n = sparse.count;
    if (!Number.isInteger(n) || n < 0 || n > count) return { ok: false, message: `accessors[${index}] has an invalid sparse count` };
    const idxView = bufferViewBytes(c, sparse.indices?.bufferView);
    const valView = bufferViewBytes(c, sparse.values?.bufferView);
    if (typeof idxView === 'string') return { ok: false, message: `accessors[${index}] sparse indices: ${idxView}` };
    if (typeof valView === 'string') return { ok: false, message: `accessors[${index}] sparse values: ${valView}` };
    const indices = new Float32Array(n);
    const idxType = sparse.indices.componentType;
    if (idxType !== 5121 && idxType !== 5123 && idxType !== 5125) return { ok: false, message: `accessors[${index}] sparse indices have component type ${String(idxType)}` };
    let err = readElements(indices, 0, idxView.view, sparse.indices.byteOffset ?? 0, 0, n, 1, idxType, false);
    const values = new Float32Array(n * size);
    err ??= readElements(values, 0, valView.view, sparse.values.byteOffset ?? 0, 0, n, size, acc.componentType, normalized);
    if (err) return { ok: false, message: `accessors[${index}] sparse: ${err}` };
    for (let i = 0; i < n; i++) {
      const at = indices[i];
      if (at >= count) return { ok: false, message: `accessors[${index}] sparse index ${at} is out of range` };
      for (let k = 0; k < size; k++) data[at * size + k] = values[i * size + k];
    }
  }
  return { ok: true, value: { data, count, size } };
}
