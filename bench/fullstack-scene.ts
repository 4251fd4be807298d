/**
 * The scene of the fullstack bench (bench/fullstack.ts): N characters of the default type on
 * a Recast navmesh, about one character per 4 m^2, each wandering between four points of its
 * own neighbourhood (the library's `wander` personal tree, legs 3 to 6 m), behavior at 30 Hz.
 * The plaza is a square grid of 2 m cells: one character starts at the centre of each cell,
 * and a few cells hold a 1 m box instead (so the navmesh has holes to path around). Seeded:
 * the same document every time for the same N.
 */
import { createRng } from '../src/core/world/index.ts';
import type { SceneDocumentInput } from '../src/runtime/scene/index.ts';

/** What the scene is made of (the default character type and library trees, as JSON). */
export interface FullstackSources {
  readonly characterType: unknown;
  /** The library trees with these ids, as documents. */
  trees(ids: readonly string[]): unknown[];
}

type Doc = SceneDocumentInput;
type Vec3 = [number, number, number];
const round = (x: number) => Math.round(x * 100) / 100;

/** Metres per grid cell side: 2 m x 2 m = one character per 4 m^2. */
const CELL = 2;

/** The scene document for n characters, ids c00000, c00001, ... */
export function fullstackScene(n: number, src: FullstackSources): Doc {
  const type = src.characterType as Doc['characterTypes'][number];
  const rng = createRng(4207 + n);
  const nBoxes = 2 + Math.round(n / 200);
  const cols = Math.ceil(Math.sqrt(n + nBoxes));
  const half = (cols * CELL) / 2;
  const cellCentre = (k: number): [number, number] => [-half + CELL / 2 + CELL * (k % cols), -half + CELL / 2 + CELL * Math.floor(k / cols)];

  // Box cells: drawn at random among all cells (never two in one cell).
  const boxCells = new Set<number>();
  while (boxCells.size < nBoxes) boxCells.add(Math.floor(rng.range(0, cols * cols)));
  const boxes = [...boxCells].sort((a, b) => a - b).map((k) => {
    const [x, z] = cellCentre(k);
    return { center: [x, 0.5, z] as Vec3, size: [1, 1, 1] as Vec3 };
  });
  const nearBox = (x: number, z: number): boolean => boxes.some((b) => Math.abs(b.center[0] - x) < 1.3 && Math.abs(b.center[2] - z) < 1.3);

  const characters: Doc['characters'] = [];
  for (let k = 0; characters.length < n; k++) {
    if (boxCells.has(k)) continue;
    const [x, z] = cellCentre(k);
    // Four points around the start, a quarter turn apart at 2.2-3 m: neighbours 3.1-4.2 m
    // apart, opposite ones 4.4-6 m. A point off the plaza is mirrored back through the start;
    // one next to a box is turned away from it.
    const theta = rng.range(0, 2 * Math.PI);
    const points: Vec3[] = [];
    for (let q = 0; q < 4; q++) {
      const r = rng.range(2.2, 3);
      let a = theta + (q * Math.PI) / 2, px = 0, pz = 0;
      for (let tries = 0; tries < 8; tries++, a += Math.PI / 8) {
        let dx = r * Math.sin(a), dz = r * Math.cos(a);
        if (Math.abs(x + dx) > half - 0.8) dx = -dx;
        if (Math.abs(z + dz) > half - 0.8) dz = -dz;
        px = x + dx; pz = z + dz;
        if (!nearBox(px, pz)) break;
      }
      points.push([round(px), 0, round(pz)]);
    }
    characters.push({
      id: `c${String(characters.length).padStart(5, '0')}`, type: type.id, position: [round(x), 0, round(z)], heading: round(rng.range(-Math.PI, Math.PI)),
      nav: { goals: [] },
      personal: { tree: 'wander', args: { p1: points[0], p2: points[1], p3: points[2], p4: points[3], pause: round(rng.range(0.5, 1.5)) } },
    });
  }
  return {
    kind: 'adapt-scene', schemaVersion: 2, seed: 2026, title: `Fullstack bench, ${n} characters`,
    description: `${n} characters of the default type wander between points of their own neighbourhood on a ${cols * CELL} m square plaza with ${nBoxes} boxes.`,
    environment: {
      navigator: 'recast', ground: { min: [-half, -half], max: [half, half] }, boxes,
      // The crowd bench's navmesh settings (tiles of 16 m at 0.25 m cells).
      build: { mode: 'tiled', cellSize: 0.25, tileSizeVoxels: 64 },
    },
    characterTypes: [type],
    characters,
    trees: src.trees(['wander', 'wander-step']) as Doc['trees'],
  };
}
