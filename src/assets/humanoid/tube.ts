/**
 * Shapes the body parts are made of: tubes through stations along an axis (limbs, trunk,
 * fingers, shoes) and ellipsoids (eyes, ears), added to a {@link MeshBuilder}, and the
 * context every part builder reads (proportions, landmarks, colours, joint indices).
 */
import type { HumanoidBoneName, SkeletonDef } from '../../core/skeleton/index.ts';
import { ringPoints, type Influences, type MeshBuilder, type Rgb, type Ring } from './mesh-builder.ts';
import type { Landmarks, Proportions, V3 } from './proportions.ts';

/** Colours of the parts, linear RGB. */
export interface PartColors {
  readonly skin: Rgb;
  readonly hair: Rgb;
  readonly shirt: Rgb;
  readonly trousers: Rgb;
  readonly shoes: Rgb;
  readonly belt: Rgb;
  readonly lips: Rgb;
  readonly eyeWhite: Rgb;
  readonly iris: Rgb;
}

/** What every part builder reads. */
export interface PartContext {
  readonly builder: MeshBuilder;
  readonly proportions: Proportions;
  readonly marks: Landmarks;
  /** Limb and trunk thickness factor. */
  readonly girth: number;
  readonly colors: PartColors;
  readonly hair: 'short' | 'long' | 'bun' | 'none';
  readonly sleeves: 'long' | 'short';
  readonly legs: 'trousers' | 'shorts';
  readonly skeleton: SkeletonDef;
}

/** The index of canonical bone `bone` in the context's skeleton; throws when it is absent. */
export function jointOf(ctx: PartContext, bone: HumanoidBoneName): number {
  const j = ctx.skeleton.humanoid[bone];
  if (j === undefined) throw new Error(`[humanoid] the skeleton has no ${bone}`);
  return j;
}

/** A side of the body: +1 left (+X), -1 right. */
export type Side = 1 | -1;

/** The bone name on a side: `sided('UpperArm', -1)` is `rightUpperArm`. */
export function sided(suffix: string, side: Side): HumanoidBoneName {
  return `${side === 1 ? 'left' : 'right'}${suffix}` as HumanoidBoneName;
}

/** `p` with x multiplied by `side`. */
export function mx(p: V3, side: Side): V3 {
  return [p[0] * side, p[1], p[2]];
}

/** A frame for a tube: its axis `t` and the two directions `u`, `v` across it (unit vectors). */
export interface TubeFrame {
  readonly origin: V3;
  readonly t: V3;
  readonly u: V3;
  readonly v: V3;
}

/** One station of a tube: where along the axis, its radii across, centre offsets, colour, weights. */
export interface Station {
  /** Distance along the axis from the frame's origin, metres. */
  readonly at: number;
  /** Radius along u, metres. */
  readonly ru: number;
  /** Radius along v, metres. */
  readonly rv: number;
  /** Centre offset along u, metres. Default 0. */
  readonly du?: number;
  /** Centre offset along v, metres. Default 0. */
  readonly dv?: number;
  readonly color: Rgb;
  readonly influences: Influences | readonly Influences[];
}

/** Options of {@link addTube}. */
export interface TubeOptions {
  /** Points around each ring. */
  readonly segments: number;
  /** Superellipse exponent of the cross-section (2 an ellipse, larger boxier). Default 2. */
  readonly exponent?: number;
  /** Close the first ring with a pole this far along the axis (beyond the first station). */
  readonly startCap?: number;
  /** Close the last ring with a pole this far along the axis. */
  readonly endCap?: number;
  /** Influences per point (from its position), overriding the stations' own. */
  readonly pointInfluences?: (p: V3) => Influences;
  /** Smoothing group shared with other surfaces (see SurfaceOptions.group). */
  readonly group?: string;
}

/** The point `origin + t*at + u*du + v*dv` of a frame. */
export function framePoint(f: TubeFrame, at: number, du: number, dv: number): V3 {
  return [
    f.origin[0] + f.t[0] * at + f.u[0] * du + f.v[0] * dv,
    f.origin[1] + f.t[1] * at + f.u[1] * du + f.v[1] * dv,
    f.origin[2] + f.t[2] * at + f.u[2] * du + f.v[2] * dv,
  ];
}

/** Adds a tube through `stations` (in increasing `at`) to the builder; returns its rings. */
export function addTube(builder: MeshBuilder, frame: TubeFrame, stations: readonly Station[], options: TubeOptions): Ring[] {
  const rings: Ring[] = stations.map((s) => {
    const points = ringPoints(framePoint(frame, s.at, s.du ?? 0, s.dv ?? 0), frame.u, frame.v, s.ru, s.rv, options.segments, options.exponent ?? 2);
    const byPoint = options.pointInfluences;
    return { points, color: s.color, influences: byPoint === undefined ? s.influences : points.map(byPoint) };
  });
  const first = stations[0], last = stations[stations.length - 1];
  builder.surface(rings, {
    startPole: options.startCap === undefined ? undefined : framePoint(frame, options.startCap, first.du ?? 0, first.dv ?? 0),
    endPole: options.endCap === undefined ? undefined : framePoint(frame, options.endCap, last.du ?? 0, last.dv ?? 0),
    group: options.group,
  });
  return rings;
}

/**
 * Adds an axis-aligned ellipsoid (radii along x, y, z) with `rings` latitude rings of
 * `segments` points, all of one colour and one set of influences.
 */
export function addEllipsoid(
  builder: MeshBuilder, center: V3, radii: V3, color: Rgb, influences: Influences,
  rings = 6, segments = 10,
): void {
  const stations: Station[] = [];
  for (let i = 1; i <= rings; i++) {
    const phi = (Math.PI * i) / (rings + 1);
    const s = Math.sin(phi);
    stations.push({ at: -Math.cos(phi) * radii[1], ru: s * radii[0], rv: s * radii[2], color, influences });
  }
  addTube(builder, { origin: center, t: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1] }, stations, {
    segments, startCap: -radii[1], endCap: radii[1],
  });
}

/** A station table row: `[at, ru, rv, du?, dv?]` in metres. */
export type StationRow = readonly [number, number, number, number?, number?];

/**
 * Stations from rows, with colour and influences from functions of `at`, and a colour seam
 * at every `seams` position (linear interpolation of the rows there).
 */
export function stationsFrom(
  rows: readonly StationRow[], color: (at: number) => Rgb, influences: (at: number) => Influences | readonly Influences[],
  seams: readonly number[] = [],
): Station[] {
  const interp = (at: number): StationRow => {
    for (let i = 0; i + 1 < rows.length; i++) {
      const a = rows[i], b = rows[i + 1];
      if (at >= a[0] && at <= b[0]) {
        const f = (at - a[0]) / (b[0] - a[0]);
        const l = (x: number | undefined, y: number | undefined): number => (x ?? 0) + ((y ?? 0) - (x ?? 0)) * f;
        return [at, l(a[1], b[1]), l(a[2], b[2]), l(a[3], b[3]), l(a[4], b[4])];
      }
    }
    throw new Error(`[humanoid] seam at ${at} lies outside the stations`);
  };
  const all: { row: StationRow; color: Rgb }[] = [];
  const sortedSeams = [...seams].sort((a, b) => a - b);
  let si = 0;
  for (const row of rows) {
    while (si < sortedSeams.length && sortedSeams[si] < row[0]) {
      const seamRow = interp(sortedSeams[si]);
      const eps = 1e-6;
      all.push({ row: seamRow, color: color(sortedSeams[si] - eps) }, { row: seamRow, color: color(sortedSeams[si] + eps) });
      si++;
    }
    all.push({ row, color: color(row[0]) });
  }
  return all.map(({ row, color: c }) => ({
    at: row[0], ru: row[1], rv: row[2], du: row[3] ?? 0, dv: row[4] ?? 0, color: c, influences: influences(row[0]),
  }));
}

/** Scales a reference-unit table row: at, radii and offsets by `B`, radius u also by `wu`, v by `wv`. */
export function scaleRows(rows: readonly StationRow[], B: number, wu: number, wv: number): StationRow[] {
  return rows.map(([at, ru, rv, du, dv]) => [at * B, ru * B * wu, rv * B * wv, (du ?? 0) * B, (dv ?? 0) * B] as const);
}
