/**
 * The neck, head, face and hair of the built-in humanoid. The head is written in fractions
 * of its own height (chin to crown, `hh`), so a child's larger head keeps its shape; `s`
 * runs from the chin (0) to the crown (1). The hair is a shell over the skull whose lower
 * edge is lower at the back than over the forehead, so the hairline reads from the front.
 */
import { chainInfluences, type Influences, type Ring } from './mesh-builder.ts';
import type { V3 } from './proportions.ts';
import { addEllipsoid, addTube, jointOf, sided, type PartContext, type Side, type StationRow } from './tube.ts';

/** Skull profile: [s, half width, half depth, 0, centre z], in head heights. */
const HEAD: readonly StationRow[] = [
  [0.02, 0.1, 0.09, 0, 0.29],
  [0.06, 0.19, 0.19, 0, 0.24],
  [0.14, 0.26, 0.29, 0, 0.165],
  [0.27, 0.3, 0.37, 0, 0.1],
  [0.42, 0.322, 0.415, 0, 0.07],
  [0.57, 0.335, 0.43, 0, 0.06],
  [0.72, 0.33, 0.425, 0, 0.05],
  [0.84, 0.29, 0.37, 0, 0.04],
  [0.93, 0.2, 0.26, 0, 0.035],
  [0.98, 0.1, 0.13, 0, 0.03],
];

/** How much of the head's height the hair adds on top of the skull. */
const HAIR_THICKNESS = 0.035;

/** The skull's half width, half depth and centre z at `s`, interpolated (clamped to the table). */
function profileAt(s: number): [number, number, number] {
  const first = HEAD[0], last = HEAD[HEAD.length - 1];
  if (s <= first[0]) return [first[1], first[2], first[4] ?? 0];
  if (s >= last[0]) return [last[1], last[2], last[4] ?? 0];
  for (let i = 0; i + 1 < HEAD.length; i++) {
    const a = HEAD[i], b = HEAD[i + 1];
    if (s <= b[0]) {
      const f = (s - a[0]) / (b[0] - a[0]);
      return [a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f, (a[4] ?? 0) + ((b[4] ?? 0) - (a[4] ?? 0)) * f];
    }
  }
  return [last[1], last[2], last[4] ?? 0];
}

/** Adds the neck: upper chest into neck into head. */
export function addNeck(ctx: PartContext): void {
  const B = ctx.proportions.body;
  const m = ctx.marks;
  const g = Math.sqrt(ctx.girth);
  const y0 = m.neck[1];
  const len = m.head[1] - y0;
  const rows: StationRow[] = [
    [-0.03 * B, 0.036 * B * g, 0.033 * B * g, 0, -0.005 * B],
    [0.005 * B, 0.031 * B * g, 0.03 * B * g, 0, -0.004 * B],
    [0.5 * len, 0.027 * B * g, 0.027 * B * g, 0, -0.002 * B],
    [len, 0.027 * B * g, 0.028 * B * g, 0, 0],
    [len + 0.12 * ctx.proportions.head, 0.024 * B * g, 0.026 * B * g, 0, 0.004 * B],
  ];
  const stops = [
    { joint: jointOf(ctx, 'upperChest'), at: -1, half: 0 },
    { joint: jointOf(ctx, 'neck'), at: -0.005 * B, half: 0.012 * B },
    { joint: jointOf(ctx, 'head'), at: len, half: 0.015 * B },
  ];
  const stations = rows.map(([at, ru, rv, du, dv]) => ({
    at, ru, rv, du, dv, color: ctx.colors.skin, influences: chainInfluences(at, stops),
  }));
  addTube(ctx.builder, { origin: [0, y0, 0], t: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1] }, stations, { segments: 12 });
}

/** Adds the skull, face (eyes, brows, nose, mouth, ears) and hair. */
export function addHead(ctx: PartContext): void {
  const hh = ctx.proportions.head;
  const chin = ctx.proportions.chinY;
  const skullH = hh * (ctx.hair === 'none' ? 1 : 1 - HAIR_THICKNESS);
  const head: Influences = [[jointOf(ctx, 'head'), 1]];
  const skin = ctx.colors.skin;
  const stations = HEAD.map(([s, rx, rz, , cz]) => ({
    at: chin + s * skullH, ru: rx * hh, rv: rz * hh, dv: (cz ?? 0) * hh, color: skin, influences: head,
  }));
  addTube(ctx.builder, { origin: [0, 0, 0], t: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1] }, stations, {
    segments: 16, startCap: chin, endCap: chin + skullH,
  });
  /** A point on the face: x and z in head heights, at height s of the skull. */
  const at = (x: number, s: number, z: number): V3 => [x * hh, chin + s * skullH, z * hh];
  for (const side of [1, -1] as const) addEyeAndBrow(ctx, side, at);
  addTube(ctx.builder, { origin: [0, 0, 0], t: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1] }, [
    { at: at(0, 0.4, 0)[1], ru: 0.06 * hh, rv: 0.05 * hh, dv: 0.46 * hh, color: skin, influences: head },
    { at: at(0, 0.435, 0)[1], ru: 0.055 * hh, rv: 0.06 * hh, dv: 0.5 * hh, color: skin, influences: head },
    { at: at(0, 0.52, 0)[1], ru: 0.035 * hh, rv: 0.035 * hh, dv: 0.485 * hh, color: skin, influences: head },
    { at: at(0, 0.6, 0)[1], ru: 0.025 * hh, rv: 0.02 * hh, dv: 0.45 * hh, color: skin, influences: head },
  ], { segments: 8, startCap: at(0, 0.39, 0)[1], endCap: at(0, 0.63, 0)[1] });
  addEllipsoid(ctx.builder, at(0, 0.265, 0.455), [0.08 * hh, 0.016 * hh, 0.025 * hh], ctx.colors.lips, head, 3, 10);
  for (const side of [1, -1] as const) {
    addEllipsoid(ctx.builder, at(side * 0.318, 0.5, 0.0), [0.035 * hh, 0.11 * hh, 0.075 * hh], skin, head, 4, 8);
  }
  if (ctx.hair !== 'none') addHair(ctx, head);
}

function addEyeAndBrow(ctx: PartContext, side: Side, at: (x: number, s: number, z: number) => V3): void {
  const hh = ctx.proportions.head;
  const m = ctx.marks;
  const eye: Influences = [[jointOf(ctx, sided('Eye', side)), 1]];
  const c: V3 = [m.eye[0] * side, m.eye[1], m.eye[2]];
  addEllipsoid(ctx.builder, c, [0.055 * hh, 0.045 * hh, 0.055 * hh], ctx.colors.eyeWhite, eye, 4, 10);
  addEllipsoid(ctx.builder, [c[0], c[1], c[2] + 0.04 * hh], [0.034 * hh, 0.036 * hh, 0.022 * hh], ctx.colors.iris, eye, 3, 8);
  const brow = at(side * 0.14, 0.7, 0.445);
  addEllipsoid(ctx.builder, brow, [0.075 * hh, 0.014 * hh, 0.02 * hh], ctx.colors.hair, [[jointOf(ctx, 'head'), 1]], 3, 8);
}

/** The hairline's height (s) around the head: `c` is the cosine from the front (1) to the back (-1). */
function hairline(style: 'short' | 'long' | 'bun', c: number): number {
  if (style === 'long') return 0.1 + 0.625 * c + 0.075 * c * c;
  return 0.55 + 0.24 * c + 0.01 * c * c;
}

/** Adds the hair: a two-sided shell (outer and inner surface) and, for a bun, the bun. */
function addHair(ctx: PartContext, head: Influences): void {
  const style = ctx.hair as 'short' | 'long' | 'bun';
  const hh = ctx.proportions.head;
  const chin = ctx.proportions.chinY;
  const nSeg = 20, nRings = 8;
  for (const scale of [1.09, 1.05]) {
    const rings: Ring[] = [];
    for (let i = 0; i < nRings; i++) {
      const t = i / nRings;
      const points: V3[] = [];
      for (let k = 0; k < nSeg; k++) {
        const theta = (2 * Math.PI * k) / nSeg;
        const cx = Math.cos(theta), cz = Math.sin(theta);
        const s0 = hairline(style, cz);
        const s = s0 + (1 - s0) * t * (2 - t);
        // below the skull's widest part long hair hangs straight instead of following the jaw
        const [rx, rz, oz] = profileAt(Math.max(s, style === 'long' ? 0.45 : 0));
        const k1 = scale * (style === 'long' && s < 0.45 ? 1.04 : 1);
        points.push([cx * rx * hh * k1, chin + s * hh * (1 - HAIR_THICKNESS) + (scale - 1) * 0.4 * hh * s, (oz + cz * rz * k1) * hh]);
      }
      rings.push({ points, color: ctx.colors.hair, influences: head });
    }
    const top: V3 = [0, scale > 1.06 ? chin + hh : chin + hh * (1 - 0.6 * HAIR_THICKNESS), 0.03 * hh];
    ctx.builder.surface(rings, { endPole: top, inward: scale < 1.06 });
  }
  if (style === 'bun') {
    addEllipsoid(ctx.builder, [0, chin + 0.8 * hh, -0.43 * hh], [0.13 * hh, 0.12 * hh, 0.12 * hh], ctx.colors.hair, head, 5, 10);
  }
}
