/**
 * The frames the renderer draws: a double buffer in shared memory with a sequence lock per
 * half. The simulation writes frame f into half f % 2 (its sequence goes odd while it
 * writes, even when done) and then publishes f as the newest frame; the renderer copies
 * the newest half out and checks that its sequence did not move meanwhile, else it takes
 * the other half. Neither side ever waits for the other. Per character: the root position
 * and heading, then model-space translations (3 per joint) and rotations (4 per joint);
 * after the characters, 4 floats per scene object (props, then thrown balls): position and
 * 1 when it is shown. In the one-thread mode the same class runs over an ordinary ArrayBuffer.
 */

/** Writes the scene objects' 4 floats each at `offset` of `data` (the simulation's props and balls). Allocates: no. */
export interface ObjectWriter {
  writeObjects(data: Float32Array, offset: number): void;
}

/** Int32 words at the start: [0] newest complete frame (-1: none), [1], [2] the halves' sequences. */
const HEADER_WORDS = 4;

/** Floats of a frame: per character root 4, then 7 per joint; 4 per object. */
export function renderFloats(joints: readonly number[], objects = 0): number {
  let n = 4 * objects;
  for (const j of joints) n += 4 + 7 * j;
  return n;
}

/** Bytes a render buffer for these joint counts and objects takes. */
export function renderBufferBytes(joints: readonly number[], objects = 0): number {
  return 4 * HEADER_WORDS + 2 * 4 * renderFloats(joints, objects);
}

/** What a side needs to read or write the buffer. */
export class RenderBuffer {
  readonly header: Int32Array;
  private readonly halves: [Float32Array, Float32Array];
  private readonly offsets: number[];

  /** Where the objects start in a frame. */
  readonly objectsOffset: number;

  constructor(readonly buffer: ArrayBufferLike, readonly joints: readonly number[], readonly objects = 0) {
    const n = renderFloats(joints, objects);
    this.header = new Int32Array(buffer, 0, HEADER_WORDS);
    this.halves = [new Float32Array(buffer, 4 * HEADER_WORDS, n), new Float32Array(buffer, 4 * HEADER_WORDS + 4 * n, n)];
    this.offsets = [];
    let at = 0;
    for (const j of joints) { this.offsets.push(at); at += 4 + 7 * j; }
    this.objectsOffset = at;
  }

  /** Starts empty (no frame yet). */
  reset(): void {
    Atomics.store(this.header, 0, -1);
  }

  /** Writes frame `frame` (the writer's side). Allocates: no. */
  write(frame: number, characters: readonly { readonly root: { readonly position: ArrayLike<number>; readonly heading: number }; readonly worldT: Float32Array; readonly worldR: Float32Array }[], objects?: ObjectWriter): void {
    const h = frame & 1, data = this.halves[h], seq = 1 + h;
    Atomics.add(this.header, seq, 1); // odd: writing
    for (let i = 0; i < characters.length; i++) {
      const c = characters[i], o = this.offsets[i], j = this.joints[i];
      data[o] = c.root.position[0]; data[o + 1] = c.root.position[1]; data[o + 2] = c.root.position[2]; data[o + 3] = c.root.heading;
      data.set(c.worldT, o + 4);
      data.set(c.worldR, o + 4 + 3 * j);
    }
    if (objects !== undefined && this.objects > 0) objects.writeObjects(data, this.objectsOffset);
    Atomics.add(this.header, seq, 1); // even: complete
    Atomics.store(this.header, 0, frame);
  }

  /**
   * Copies the newest complete frame into `out` (renderFloats long); returns its number, or
   * -1 when there is none yet or the writer kept overtaking (the caller keeps its last
   * frame). Allocates: no.
   */
  read(out: Float32Array): number {
    for (let attempt = 0; attempt < 4; attempt++) {
      const frame = Atomics.load(this.header, 0);
      if (frame < 0) return -1;
      const seq = 1 + (frame & 1);
      const before = Atomics.load(this.header, seq);
      if ((before & 1) === 1) continue;
      out.set(this.halves[frame & 1]);
      if (Atomics.load(this.header, seq) === before) return frame;
    }
    return -1;
  }

  /** Where character i's data starts in a copied frame. */
  offset(i: number): number { return this.offsets[i]; }
}
