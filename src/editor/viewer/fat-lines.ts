/**
 * Line segments a few pixels wide (WebGL draws plain lines one pixel wide), over three's
 * LineSegments2, sized once for the most segments an overlay draws: the overlay writes
 * segment endpoints (and colours) into the buffers in place and says how many it wrote, so
 * a frame allocates nothing. Drawn over everything else (no depth test).
 */
import type * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';

/** Options for {@link createFatLines}. */
export interface FatLinesOptions {
  /** Line width, CSS pixels. */
  readonly width: number;
  /** One colour for every segment (sRGB hex); without it, per-vertex colours. */
  readonly color?: number;
  readonly opacity?: number;
  readonly renderOrder?: number;
}

/** Wide line segments. */
export interface FatLines {
  readonly object: LineSegments2;
  readonly material: LineMaterial;
  /** 6 floats per segment: start x y z, end x y z (world metres). */
  readonly positions: Float32Array;
  /** 6 floats per segment: start r g b, end r g b (linear), when made with vertex colours. */
  readonly colors: Float32Array;
  /** Draws the first n segments and uploads what was written. Allocates: no. */
  commit(n: number): void;
  /** The drawing size the widths are measured in (CSS pixels). Allocates: no. */
  setResolution(width: number, height: number): void;
  dispose(): void;
}

/** Makes room for `maxSegments` segments. Bind-time: allocates. */
export function createFatLines(maxSegments: number, options: FatLinesOptions): FatLines {
  const n = Math.max(1, maxSegments);
  const vertexColors = options.color === undefined;
  const positions = new Float32Array(6 * n), colors = new Float32Array(vertexColors ? 6 * n : 6);
  const geometry = new LineSegmentsGeometry();
  geometry.setPositions(positions);
  if (vertexColors) geometry.setColors(colors);
  const material = new LineMaterial({
    linewidth: options.width, worldUnits: false, vertexColors, depthTest: false, depthWrite: false, transparent: true,
    opacity: options.opacity ?? 1, ...(options.color !== undefined ? { color: options.color } : {}),
  });
  const object = new LineSegments2(geometry, material);
  object.frustumCulled = false;
  object.renderOrder = options.renderOrder ?? 10;
  const start = geometry.getAttribute('instanceStart') as THREE.InterleavedBufferAttribute;
  const colorStart = vertexColors ? (geometry.getAttribute('instanceColorStart') as THREE.InterleavedBufferAttribute) : undefined;
  geometry.instanceCount = 0;
  return {
    object, material, positions, colors,
    commit(count) {
      geometry.instanceCount = count;
      start.data.needsUpdate = true;
      if (colorStart) colorStart.data.needsUpdate = true;
    },
    setResolution(width, height) { material.resolution.set(width, height); },
    dispose() {
      geometry.dispose();
      material.dispose();
      object.removeFromParent();
    },
  };
}
