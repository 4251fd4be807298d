/**
 * A byte channel in shared memory: one side writes a JSON value, the other reads it after a
 * hand-over through Atomics (protocol.ts). Typed arrays survive the trip (tagged), and so do
 * doubles, exactly (JSON numbers round-trip every finite double); NaN and infinities are
 * tagged too. Text goes through an ordinary buffer: TextEncoder and TextDecoder do not take
 * views of shared memory in every engine.
 */

const TYPED = {
  Float64Array, Float32Array, Int32Array, Uint32Array, Int16Array, Uint16Array, Int8Array, Uint8Array, Uint8ClampedArray,
} as const;
type TypedName = keyof typeof TYPED;

function replacer(_key: string, value: unknown): unknown {
  if (typeof value === 'number' && !Number.isFinite(value)) return { $num: String(value) };
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) {
    const name = value.constructor.name as TypedName;
    return { $ta: name, v: Array.from(value as unknown as ArrayLike<number>, (x) => (Number.isFinite(x) ? x : String(x))) };
  }
  return value;
}

function reviver(_key: string, value: unknown): unknown {
  if (typeof value === 'object' && value !== null) {
    const o = value as { $ta?: TypedName; v?: (number | string)[]; $num?: string };
    if (o.$num !== undefined) return Number(o.$num);
    if (o.$ta !== undefined && o.v !== undefined && Object.hasOwn(TYPED, o.$ta)) return TYPED[o.$ta].from(o.v.map(Number));
  }
  return value;
}

/** Encodes a value (typed arrays and non-finite numbers included) as JSON text. */
export function encodeValue(value: unknown): string {
  return JSON.stringify(value, replacer);
}

/** Decodes what encodeValue wrote. */
export function decodeValue(text: string): unknown {
  return JSON.parse(text, reviver);
}

/** A channel over `bytes` of `buffer` from `offset`: a length word, then UTF-8. */
export class ByteChannel {
  private readonly len: Int32Array;
  private readonly data: Uint8Array;
  private readonly encoder = new TextEncoder();
  private readonly decoder = new TextDecoder();

  constructor(buffer: ArrayBufferLike, offset: number, readonly bytes: number) {
    this.len = new Int32Array(buffer, offset, 1);
    this.data = new Uint8Array(buffer, offset + 8, bytes - 8);
  }

  /** Writes a value; nothing (length 0) for undefined. Throws a RangeError when it does not fit. */
  write(value: unknown): void {
    if (value === undefined) { this.len[0] = 0; return; }
    const text = this.encoder.encode(encodeValue(value));
    if (text.length > this.data.length) throw new RangeError(`[workers] a message of ${text.length} bytes does not fit a channel of ${this.data.length}`);
    this.data.set(text);
    this.len[0] = text.length;
  }

  /** Reads the last value written (undefined when empty). */
  read(): unknown {
    const n = this.len[0];
    if (n === 0) return undefined;
    return decodeValue(this.decoder.decode(this.data.slice(0, n)));
  }
}
