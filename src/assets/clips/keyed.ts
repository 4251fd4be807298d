/**
 * Keyframed parameter tracks for authoring: a clip's pose parameters (angles, offsets) are
 * given at a few key times and interpolated with cubic Hermite curves. Tangents follow
 * Catmull-Rom, except that the first and last keys, keys marked `hold`, and keys where a
 * value turns (a peak or a valley) get zero slope, so curves never overshoot their keys.
 */

/** A record of named numbers (a pose's parameters). */
export type Params<F extends string> = Record<F, number>;

/** One key: the time in seconds and the values that change there. */
export interface Key<F extends string> {
  readonly t: number;
  /** Values at this key. Missing ones carry over from the previous key (or from `base`). */
  readonly v?: Partial<Params<F>>;
  /** Start from `base` instead of the previous key before applying `v` (back to neutral). */
  readonly reset?: boolean;
  /** Zero slope here for every value (a pause). */
  readonly hold?: boolean;
}

/** A compiled track: sample it at any time. */
export interface KeyedTrack<F extends string> {
  /** Writes the values at time t (seconds; clamped to the keys' span) into `out`. */
  sample(t: number, out: Params<F>): Params<F>;
  /** The time of the last key. */
  readonly end: number;
}

/** Compiles keys over `base` (see {@link Key}); keys must be in time order. Allocates. */
export function createKeyedTrack<F extends string>(
  fields: readonly F[], base: Params<F>, keys: readonly Key<F>[],
): KeyedTrack<F> {
  if (keys.length === 0) throw new Error('[clips] a keyed track needs at least one key');
  const nk = keys.length;
  const times = keys.map((k) => k.t);
  for (let i = 1; i < nk; i++) if (!(times[i] > times[i - 1])) throw new Error('[clips] keys must be in increasing time order');
  const values = fields.map(() => new Float64Array(nk));
  const slopes = fields.map(() => new Float64Array(nk));
  const current = { ...base };
  for (let i = 0; i < nk; i++) {
    if (keys[i].reset) Object.assign(current, base);
    Object.assign(current, keys[i].v ?? {});
    fields.forEach((f, fi) => { values[fi][i] = current[f]; });
  }
  fields.forEach((_, fi) => {
    const v = values[fi], m = slopes[fi];
    for (let i = 1; i < nk - 1; i++) {
      if (keys[i].hold) continue;
      const a = v[i] - v[i - 1], b = v[i + 1] - v[i];
      if (a * b <= 0) continue; // a turn: flat
      m[i] = (v[i + 1] - v[i - 1]) / (times[i + 1] - times[i - 1]);
    }
  });
  return {
    end: times[nk - 1],
    sample(t, out) {
      let i = 0;
      while (i < nk - 2 && t >= times[i + 1]) i++;
      if (nk === 1 || t <= times[0]) {
        fields.forEach((f, fi) => { out[f] = values[fi][0]; });
        return out;
      }
      if (t >= times[nk - 1]) {
        fields.forEach((f, fi) => { out[f] = values[fi][nk - 1]; });
        return out;
      }
      const h = times[i + 1] - times[i];
      const s = (t - times[i]) / h;
      const s2 = s * s, s3 = s2 * s;
      const h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      fields.forEach((f, fi) => {
        const v = values[fi], m = slopes[fi];
        out[f] = h00 * v[i] + h10 * h * m[i] + h01 * v[i + 1] + h11 * h * m[i + 1];
      });
      return out;
    },
  };
}

/** 3s^2 - 2s^3 on [0, 1], clamped outside. */
export function smoothstep(s: number): number {
  const x = s < 0 ? 0 : s > 1 ? 1 : s;
  return x * x * (3 - 2 * x);
}

/** A bump on [0, 1]: 0 at both ends with zero slope, 1 at `peak`. */
export function bump(s: number, peak = 0.5): number {
  if (s <= 0 || s >= 1) return 0;
  // warp s so that peak maps to 0.5, then sin^2
  const g = Math.log(0.5) / Math.log(peak);
  const w = Math.pow(s, g);
  const b = Math.sin(Math.PI * w);
  return b * b;
}

/** Cubic Hermite from p0 to p1 over s in [0, 1] with slopes m0, m1 (per unit s). */
export function hermite(p0: number, m0: number, p1: number, m1: number, s: number): number {
  const s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
}

/** Degrees to radians. */
export const DEG = Math.PI / 180;
