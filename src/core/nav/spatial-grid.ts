/**
 * A hashed uniform grid over the x-z plane for neighbour queries among agents. Built from a
 * positions array (3 floats per agent) every frame; buckets are linked lists threaded through
 * `next`, so rebuilding and querying allocate nothing. Cells hash into a power-of-two table;
 * two cells may share a bucket, so callers always test distances themselves.
 */

/** The grid. */
export interface SpatialGrid {
  /** Cell edge, metres. */
  readonly cellSize: number;
  /** Rebuilds from positions of agents 0..n-1 (3 floats each, x y z), skipping those with active[i] === 0. Allocates: no. */
  rebuild(positions: Float64Array, active: Uint8Array, n: number): void;
  /**
   * Writes into out (up to its length) the agents in the 3 x 3 cells around agent i's cell,
   * i itself included; returns how many. Candidates only: test the distance. Every agent
   * within cellSize of i is among them. Allocates: no.
   */
  queryAround(i: number, out: Int32Array): number;
  /** As queryAround, around the point p[offset], p[offset + 2]. Allocates: no. */
  queryPoint(p: Float64Array, offset: number, out: Int32Array): number;
}

function hashCell(ix: number, iz: number, mask: number): number {
  return (Math.imul(ix, 73856093) ^ Math.imul(iz, 19349663)) & mask;
}

/** Makes a grid for up to `capacity` agents with cells of `cellSize` metres. */
export function createSpatialGrid(capacity: number, cellSize: number): SpatialGrid {
  let nBuckets = 64;
  while (nBuckets < 2 * capacity) nBuckets *= 2;
  const mask = nBuckets - 1;
  const head = new Int32Array(nBuckets).fill(-1);
  const next = new Int32Array(Math.max(1, capacity)).fill(-1);
  const cellX = new Int32Array(Math.max(1, capacity));
  const cellZ = new Int32Array(Math.max(1, capacity));
  const inv = 1 / cellSize;
  const gather = (cx: number, cz: number, out: Int32Array): number => {
    let k = 0;
    for (let ix = cx - 1; ix <= cx + 1; ix++) {
      for (let iz = cz - 1; iz <= cz + 1; iz++) {
        for (let j = head[hashCell(ix, iz, mask)]; j >= 0; j = next[j]) {
          if (cellX[j] !== ix || cellZ[j] !== iz) continue;
          if (k < out.length) out[k++] = j;
        }
      }
    }
    return k;
  };
  return {
    cellSize,
    rebuild(positions, active, count) {
      head.fill(-1);
      const n = count < capacity ? count : capacity;
      for (let i = 0; i < n; i++) {
        if (active[i] === 0) continue;
        const ix = Math.floor(positions[3 * i] * inv);
        const iz = Math.floor(positions[3 * i + 2] * inv);
        cellX[i] = ix;
        cellZ[i] = iz;
        const h = hashCell(ix, iz, mask);
        next[i] = head[h];
        head[h] = i;
      }
    },
    queryAround(i, out) {
      return gather(cellX[i], cellZ[i], out);
    },
    queryPoint(p, offset, out) {
      return gather(Math.floor(p[offset] * inv), Math.floor(p[offset + 2] * inv), out);
    },
  };
}
