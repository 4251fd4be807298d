/**
 * Ground height fields for the pose side (DESIGN.md section 5: leg IK onto the ground
 * height): a flat plane, and a regular grid of heights sampled bilinearly, built from the
 * level's walkable triangles. The pose workers hold one of these; they never ask the navmesh
 * in another thread.
 */
/**
 * The ground under the character, from a height field the pose side holds (never the navmesh
 * in another thread). Takes an array rather than numbers so that no double is boxed per call.
 */
export interface GroundQuery {
  /**
   * Reads world x = io[o] and z = io[o + 2]; writes the ground height to io[o + 1] and the
   * unit ground normal to io[o + 3 .. o + 5]. Allocates: no.
   */
  sample(io: Float64Array, o: number): void;
}

/** The plane y = `height` (default 0) with the normal +Y. */
export class FlatGround implements GroundQuery {
  constructor(readonly height = 0) {}

  sample(io: Float64Array, o: number): void {
    io[o + 1] = this.height;
    io[o + 3] = 0; io[o + 4] = 1; io[o + 5] = 0;
  }
}

/** The ground plane y = 0, shared (it holds no state). */
export const flatGround: GroundQuery = new FlatGround(0);

/** A height field's layout and samples, as plain data (it travels to workers as is). */
export interface HeightFieldData {
  /** World x and z of sample (0, 0). */
  readonly originX: number;
  readonly originZ: number;
  /** Spacing of the samples in metres. */
  readonly cellSize: number;
  /** Samples along x and along z (each at least 2). */
  readonly nx: number;
  readonly nz: number;
  /** Heights, row-major: heights[iz * nx + ix]. */
  readonly heights: Float32Array;
}

/**
 * A grid of ground heights, sampled bilinearly; outside the grid the edge value holds. The
 * normal is the gradient of the bilinear surface at the point.
 */
export class HeightField implements GroundQuery {
  private readonly invCell: number;

  constructor(readonly data: HeightFieldData) {
    if (data.nx < 2 || data.nz < 2 || !(data.cellSize > 0) || data.heights.length !== data.nx * data.nz) {
      throw new Error('[ground] a height field needs nx, nz >= 2, a positive cell size and nx * nz heights');
    }
    this.invCell = 1 / data.cellSize;
  }

  sample(io: Float64Array, o: number): void {
    const d = this.data, h = d.heights, nx = d.nx, inv = this.invCell;
    let fx = (io[o] - d.originX) * inv, fz = (io[o + 2] - d.originZ) * inv;
    fx = fx < 0 ? 0 : fx > nx - 1 ? nx - 1 : fx === fx ? fx : 0;
    fz = fz < 0 ? 0 : fz > d.nz - 1 ? d.nz - 1 : fz === fz ? fz : 0;
    let ix = Math.floor(fx), iz = Math.floor(fz);
    if (ix > nx - 2) ix = nx - 2;
    if (iz > d.nz - 2) iz = d.nz - 2;
    const u = fx - ix, v = fz - iz, k = iz * nx + ix;
    const h00 = h[k], h10 = h[k + 1], h01 = h[k + nx], h11 = h[k + nx + 1];
    io[o + 1] = (h00 * (1 - u) + h10 * u) * (1 - v) + (h01 * (1 - u) + h11 * u) * v;
    // Gradient of the bilinear patch (per metre), normal = (-dh/dx, 1, -dh/dz) normalized.
    const dx = ((h10 - h00) * (1 - v) + (h11 - h01) * v) * inv;
    const dz = ((h01 - h00) * (1 - u) + (h11 - h10) * u) * inv;
    const n = 1 / Math.sqrt(dx * dx + 1 + dz * dz);
    io[o + 3] = -dx * n; io[o + 4] = n; io[o + 5] = -dz * n;
  }
}

/**
 * Rasterizes walkable triangles (world positions, 3 floats a vertex; indices, 3 a triangle)
 * into a height field with samples every `cellSize` metres over their x-z bounds. A sample
 * takes the highest triangle above it at or below `maxHeight` (so a roof over a floor does
 * not hide the floor when maxHeight is set); samples no triangle covers take `fallback`.
 * Bind-time: allocates.
 */
export function heightFieldFromTriangles(
  positions: ArrayLike<number>, indices: ArrayLike<number>, cellSize: number,
  options: { readonly maxHeight?: number; readonly fallback?: number; readonly maxSamples?: number } = {},
): HeightField {
  const maxHeight = options.maxHeight ?? Infinity, fallback = options.fallback ?? 0;
  let x0 = Infinity, z0 = Infinity, x1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    x0 = Math.min(x0, positions[i]); x1 = Math.max(x1, positions[i]);
    z0 = Math.min(z0, positions[i + 2]); z1 = Math.max(z1, positions[i + 2]);
  }
  if (!(x1 >= x0) || !(z1 >= z0) || !(cellSize > 0)) throw new Error('[ground] no finite triangles to rasterize');
  const nx = Math.max(2, Math.ceil((x1 - x0) / cellSize) + 1), nz = Math.max(2, Math.ceil((z1 - z0) / cellSize) + 1);
  if (nx * nz > (options.maxSamples ?? 16_000_000)) throw new Error(`[ground] a ${nx} x ${nz} height field is over the sample cap`);
  const heights = new Float32Array(nx * nz).fill(-Infinity);
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const a = 3 * indices[t], b = 3 * indices[t + 1], c = 3 * indices[t + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const bx = positions[b], by = positions[b + 1], bz = positions[b + 2];
    const cx = positions[c], cy = positions[c + 1], cz = positions[c + 2];
    const det = (bz - cz) * (ax - cx) + (cx - bx) * (az - cz);
    if (Math.abs(det) < 1e-12) continue; // vertical or degenerate: no height to give
    const ix0 = Math.max(0, Math.ceil((Math.min(ax, bx, cx) - x0) / cellSize - 1e-9));
    const ix1 = Math.min(nx - 1, Math.floor((Math.max(ax, bx, cx) - x0) / cellSize + 1e-9));
    const iz0 = Math.max(0, Math.ceil((Math.min(az, bz, cz) - z0) / cellSize - 1e-9));
    const iz1 = Math.min(nz - 1, Math.floor((Math.max(az, bz, cz) - z0) / cellSize + 1e-9));
    for (let iz = iz0; iz <= iz1; iz++) {
      const pz = z0 + iz * cellSize;
      for (let ix = ix0; ix <= ix1; ix++) {
        const px = x0 + ix * cellSize;
        const l1 = ((bz - cz) * (px - cx) + (cx - bx) * (pz - cz)) / det;
        const l2 = ((cz - az) * (px - cx) + (ax - cx) * (pz - cz)) / det;
        const l3 = 1 - l1 - l2;
        if (l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9) continue;
        const y = l1 * ay + l2 * by + l3 * cy;
        const k = iz * nx + ix;
        if (y <= maxHeight && y > heights[k]) heights[k] = y;
      }
    }
  }
  for (let k = 0; k < heights.length; k++) if (heights[k] === -Infinity) heights[k] = fallback;
  return new HeightField({ originX: x0, originZ: z0, cellSize, nx, nz, heights });
}
