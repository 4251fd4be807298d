/**
 * Step 1 of import: bytes to glTF JSON plus its binary buffers. The GLB chunk table is
 * checked against the byte count before anything reads it, so a truncated file gets its own
 * diagnostic; data: URIs are decoded with gltf-transform's BufferUtils. External files are
 * refused: import is bytes in, data out, the same in Node and in the browser.
 */
import { BufferUtils, type GLTF } from '@gltf-transform/core';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';

/** A parsed container: the JSON document and `buffers[i]` for `json.buffers[i]`. */
export interface GltfContainer {
  readonly json: GLTF.IGLTF;
  /** Bytes of each buffer; undefined where a buffer has no data (allowed if unused). */
  readonly buffers: (Uint8Array | undefined)[];
  readonly isBinary: boolean;
}

/** Success or diagnostics. */
export type ContainerResult = { ok: true; container: GltfContainer } | { ok: false; diagnostics: Diagnostic[] };

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

function fail(code: Parameters<typeof diagnostic>[0], message: string): ContainerResult {
  return { ok: false, diagnostics: [diagnostic(code, [], message)] };
}

function formatBytes(n: number): string {
  if (n >= 1024 * 1024) return `${(n / (1024 * 1024)).toFixed(1)} MiB (${n} bytes)`;
  if (n >= 1024) return `${(n / 1024).toFixed(1)} KiB (${n} bytes)`;
  return `${n} bytes`;
}

/** Checks the GLB header and chunk table against the byte count before anything reads them. */
function checkGlb(bytes: Uint8Array, view: DataView): Diagnostic | null {
  if (bytes.byteLength < 20) return diagnostic('import/truncated', [], `The GLB is ${bytes.byteLength} bytes long, shorter than its 12-byte header and first chunk header.`);
  const version = view.getUint32(4, true);
  if (version !== 2) return diagnostic('import/bad-json', ['asset', 'version'], `The GLB container is version ${version}; only glTF 2.0 is supported.`);
  const declared = view.getUint32(8, true);
  if (declared > bytes.byteLength) return diagnostic('import/truncated', [], `The GLB header declares ${declared} bytes but the file has ${bytes.byteLength}: it was cut short.`);
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) return diagnostic('import/truncated', [], 'The first GLB chunk is not the JSON chunk.');
  if (20 + jsonLength > bytes.byteLength) return diagnostic('import/truncated', [], `The GLB JSON chunk needs ${jsonLength} bytes but only ${bytes.byteLength - 20} follow its header.`);
  const binAt = 20 + jsonLength;
  if (bytes.byteLength >= binAt + 8 && view.getUint32(binAt + 4, true) === CHUNK_BIN) {
    const binLength = view.getUint32(binAt, true);
    if (binAt + 8 + binLength > bytes.byteLength) return diagnostic('import/truncated', [], `The GLB binary chunk needs ${binLength} bytes but only ${bytes.byteLength - binAt - 8} follow its header.`);
  } else if (bytes.byteLength > binAt && bytes.byteLength < binAt + 8) {
    return diagnostic('import/truncated', [], 'The GLB ends inside a chunk header.');
  }
  return null;
}

function isObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function checkJson(json: unknown): Diagnostic | null {
  if (!isObject(json)) return diagnostic('import/bad-json', [], 'The glTF JSON is not an object.');
  const asset = json.asset;
  if (!isObject(asset) || typeof asset.version !== 'string') return diagnostic('import/bad-json', ['asset'], 'The glTF JSON has no asset.version: it is not a glTF document.');
  if (!asset.version.startsWith('2.')) return diagnostic('import/bad-json', ['asset', 'version'], `The glTF is version ${asset.version}; only glTF 2.0 is supported.`);
  for (const key of ['nodes', 'skins', 'animations', 'accessors', 'bufferViews', 'buffers', 'scenes'] as const) {
    if (json[key] !== undefined && !Array.isArray(json[key])) return diagnostic('import/bad-json', [key], `"${key}" is not an array.`);
  }
  return null;
}

/** Decodes a data: URI; null when it is not one or does not decode. */
function decodeDataUri(uri: string): Uint8Array | null {
  if (!uri.startsWith('data:')) return null;
  const comma = uri.indexOf(',');
  if (comma < 0) return null;
  try {
    return BufferUtils.createBufferFromDataURI(uri);
  } catch {
    return null;
  }
}

/**
 * Parses `bytes` as GLB (by its magic number) or glTF JSON. Checks the size cap first.
 * Never throws; malformed input comes back as diagnostics.
 */
export async function readGltfContainer(bytes: Uint8Array, maxBytes: number): Promise<ContainerResult> {
  if (bytes.byteLength > maxBytes) {
    return fail('import/too-large', `The file is ${formatBytes(bytes.byteLength)}, over the import cap of ${formatBytes(maxBytes)}.`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const isBinary = bytes.byteLength >= 4 && view.getUint32(0, true) === GLB_MAGIC;
  let json: unknown;
  let bin: Uint8Array | undefined;
  if (isBinary) {
    const bad = checkGlb(bytes, view);
    if (bad) return { ok: false, diagnostics: [bad] };
    const jsonLength = view.getUint32(12, true);
    try {
      json = JSON.parse(new TextDecoder('utf-8').decode(bytes.subarray(20, 20 + jsonLength)));
    } catch (e) {
      return fail('import/bad-json', `The GLB JSON chunk does not parse: ${e instanceof Error ? e.message : String(e)}`);
    }
    const binAt = 20 + jsonLength;
    if (bytes.byteLength >= binAt + 8 && view.getUint32(binAt + 4, true) === CHUNK_BIN) {
      bin = bytes.subarray(binAt + 8, binAt + 8 + view.getUint32(binAt, true));
    }
  } else {
    let first = 0;
    while (first < bytes.byteLength && first < 64 && bytes[first] <= 0x20) first++;
    if (first >= bytes.byteLength || bytes[first] !== 0x7b /* { */) {
      return fail('import/not-gltf', 'The bytes are neither a GLB container (no "glTF" magic) nor glTF JSON (no opening brace).');
    }
    try {
      json = JSON.parse(new TextDecoder('utf-8', { fatal: false }).decode(bytes));
    } catch (e) {
      return fail('import/bad-json', `The glTF JSON does not parse: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  const bad = checkJson(json);
  if (bad) return { ok: false, diagnostics: [bad] };
  const gltf = json as GLTF.IGLTF;
  const buffers: (Uint8Array | undefined)[] = [];
  const bufferDefs = gltf.buffers ?? [];
  for (let i = 0; i < bufferDefs.length; i++) {
    const def = bufferDefs[i] as GLTF.IBuffer | undefined;
    if (!isObject(def)) return fail('import/bad-json', `buffers[${i}] is not an object.`);
    if (def.uri === undefined) {
      buffers.push(isBinary && i === 0 ? bin : undefined);
      continue;
    }
    if (typeof def.uri !== 'string') return fail('import/bad-json', `buffers[${i}].uri is not a string.`);
    const data = decodeDataUri(def.uri);
    if (data) {
      buffers.push(data);
    } else if (def.uri.startsWith('data:')) {
      return fail('import/bad-json', `buffers[${i}] has a data: URI that does not decode.`);
    } else {
      return { ok: false, diagnostics: [diagnostic('import/external-resource', ['buffers', i, 'uri'], `buffers[${i}] lives in the external file "${def.uri}"; import reads one file only (embed the buffer or use a .glb).`)] };
    }
  }
  return { ok: true, container: { json: gltf, buffers, isBinary } };
}
