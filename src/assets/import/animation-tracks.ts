/**
 * Step 4 of import: a glTF animation's channels as tracks, and sampling a track at a time
 * (LINEAR: lerp and shortest-arc slerp; STEP; CUBICSPLINE: Hermite, glTF 2.0 appendix C).
 * Scale and morph-weight channels are counted, not read: scale stays at rest.
 */
import type { GLTF } from '@gltf-transform/core';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { readFloatAccessor } from './accessors.ts';
import type { GltfContainer } from './gltf-container.ts';

/** One rotation or translation channel. `values` holds 3 (or, for CUBICSPLINE, 9) or 4 (12) per key. */
export interface Track {
  readonly node: number;
  readonly path: 'translation' | 'rotation';
  readonly times: Float32Array;
  readonly values: Float32Array;
  readonly interpolation: 'LINEAR' | 'STEP' | 'CUBICSPLINE';
}

/** A glTF animation's usable channels and its time span. */
export interface AnimationTracks {
  readonly index: number;
  readonly name: string | undefined;
  readonly tracks: Track[];
  /** First and last key time over all tracks, seconds. */
  readonly start: number;
  readonly end: number;
  /** The keys' common rate in Hz when every track's keys are uniformly spaced alike, else null. */
  readonly sourceFps: number | null;
  readonly hasScale: boolean;
  readonly hasWeights: boolean;
}

/** Checks that times are finite and non-decreasing. */
function timesValid(times: Float32Array): boolean {
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i])) return false;
    if (i > 0 && times[i] < times[i - 1]) return false;
  }
  return true;
}

/** The uniform key spacing of `times` (seconds), or 0 when uneven (1% tolerance). */
function uniformStep(times: Float32Array): number {
  if (times.length < 3) return 0;
  const dt = (times[times.length - 1] - times[0]) / (times.length - 1);
  if (!(dt > 0)) return 0;
  for (let i = 1; i < times.length; i++) if (Math.abs(times[i] - times[i - 1] - dt) > 0.01 * dt) return 0;
  return dt;
}

/** Reads animation `index`'s channels into tracks. Unreadable channels are skipped with a diagnostic. */
export function readAnimationTracks(c: GltfContainer, index: number, nNodes: number, diagnostics: Diagnostic[]): AnimationTracks {
  const anim = (c.json.animations ?? [])[index] as GLTF.IAnimation | undefined;
  const channels = (anim && Array.isArray(anim.channels) ? anim.channels : []) as GLTF.IAnimationChannel[];
  const samplers = (anim && Array.isArray(anim.samplers) ? anim.samplers : []) as GLTF.IAnimationSampler[];
  const tracks: Track[] = [];
  let hasScale = false, hasWeights = false;
  let start = Infinity, end = -Infinity;
  let step = -1; // -1: none seen yet; 0: uneven
  for (let ci = 0; ci < channels.length; ci++) {
    const ch = channels[ci];
    const path = ch?.target?.path;
    const skip = (why: string): void => { diagnostics.push(diagnostic('import/channel-skipped', ['animations', index, 'channels', ci], `Channel ${ci} of animation ${anim?.name ?? index}: ${why}`)); };
    if (path === 'scale') { hasScale = true; continue; }
    if (path === 'weights') { hasWeights = true; continue; }
    if (path !== 'translation' && path !== 'rotation') { skip(`target path ${String(path)} is not supported.`); continue; }
    const node = ch.target.node;
    if (node === undefined) continue; // targets an extension's property (KHR_animation_pointer)
    if (!Number.isInteger(node) || node < 0 || node >= nNodes) { skip(`targets node ${String(node)}, which does not exist.`); continue; }
    const sampler = Number.isInteger(ch.sampler) ? samplers[ch.sampler] : undefined;
    if (!sampler || typeof sampler !== 'object') { skip(`sampler ${String(ch.sampler)} does not exist.`); continue; }
    const interpolation = sampler.interpolation ?? 'LINEAR';
    if (interpolation !== 'LINEAR' && interpolation !== 'STEP' && interpolation !== 'CUBICSPLINE') { skip(`interpolation ${String(interpolation)} is unknown.`); continue; }
    const input = readFloatAccessor(c, sampler.input);
    if (!input.ok) { skip(input.message); continue; }
    const output = readFloatAccessor(c, sampler.output);
    if (!output.ok) { skip(output.message); continue; }
    const times = input.value.data;
    const size = path === 'rotation' ? 4 : 3;
    const perKey = interpolation === 'CUBICSPLINE' ? 3 * size : size;
    if (times.length === 0 || input.value.size !== 1) { skip('has no key times.'); continue; }
    if (!timesValid(times)) { skip('key times are not finite and increasing.'); continue; }
    if (output.value.size !== size || output.value.data.length !== times.length * perKey) {
      skip(`has ${output.value.data.length} output values for ${times.length} keys of ${perKey}.`);
      continue;
    }
    let finite = true;
    const values = output.value.data;
    for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) { finite = false; break; }
    if (!finite) { skip('output values are not finite.'); continue; }
    tracks.push({ node, path, times, values, interpolation });
    start = Math.min(start, times[0]);
    end = Math.max(end, times[times.length - 1]);
    if (times.length >= 3) {
      const dt = uniformStep(times);
      if (step === -1) step = dt;
      else if (step > 0 && Math.abs(dt - step) > 0.01 * step) step = 0;
    }
  }
  let sourceFps: number | null = null;
  if (step > 0) {
    sourceFps = 1 / step;
    const rounded = Math.round(sourceFps);
    if (Math.abs(sourceFps - rounded) < 0.005 * rounded) sourceFps = rounded;
  }
  if (tracks.length === 0) { start = 0; end = 0; }
  return { index, name: typeof anim?.name === 'string' && anim.name.length > 0 ? anim.name : undefined, tracks, start, end, sourceFps, hasScale, hasWeights };
}

/** The key interval for `time`: largest i with times[i] <= time (clamped to the ends). */
function findKey(times: Float32Array, time: number): number {
  let lo = 0, hi = times.length - 1;
  if (time <= times[0]) return 0;
  if (time >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= time) lo = mid; else hi = mid;
  }
  return lo;
}

/** Writes the track's value at `time` (seconds) into `out` at `o` (3 or 4 floats). Allocates: no. */
export function sampleTrack(track: Track, time: number, out: Float64Array, o: number): void {
  const { times, values } = track;
  const size = track.path === 'rotation' ? 4 : 3;
  const cubic = track.interpolation === 'CUBICSPLINE';
  const stride = cubic ? 3 * size : size;
  const valueAt = cubic ? size : 0; // CUBICSPLINE keys: in-tangent, value, out-tangent
  const i = findKey(times, time);
  const last = times.length - 1;
  if (i >= last || time <= times[0] || track.interpolation === 'STEP') {
    const at = (time <= times[0] ? 0 : i) * stride + valueAt;
    for (let k = 0; k < size; k++) out[o + k] = values[at + k];
  } else {
    const t0 = times[i], t1 = times[i + 1];
    const dt = t1 - t0;
    const u = dt > 0 ? (time - t0) / dt : 0;
    const a = i * stride, b = (i + 1) * stride;
    if (cubic) {
      const u2 = u * u, u3 = u2 * u;
      const h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      for (let k = 0; k < size; k++) {
        out[o + k] = h00 * values[a + size + k] + h10 * dt * values[a + 2 * size + k] + h01 * values[b + size + k] + h11 * dt * values[b + k];
      }
    } else if (size === 3) {
      for (let k = 0; k < 3; k++) out[o + k] = values[a + k] + (values[b + k] - values[a + k]) * u;
    } else {
      slerpInto(values, a, values, b, u, out, o);
    }
  }
  if (size === 4) {
    const x = out[o], y = out[o + 1], z = out[o + 2], w = out[o + 3];
    const len = Math.sqrt(x * x + y * y + z * z + w * w);
    if (len > 1e-12) { out[o] = x / len; out[o + 1] = y / len; out[o + 2] = z / len; out[o + 3] = w / len; } else { out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1; }
  }
}

/** Shortest-arc slerp in float64 between quaternions a and b (need not be unit). */
function slerpInto(qa: Float32Array, a: number, qb: Float32Array, b: number, u: number, out: Float64Array, o: number): void {
  const ax = qa[a], ay = qa[a + 1], az = qa[a + 2], aw = qa[a + 3];
  let bx = qb[b], by = qb[b + 1], bz = qb[b + 2], bw = qb[b + 3];
  let d = ax * bx + ay * by + az * bz + aw * bw;
  if (d < 0) { d = -d; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let ka = 1 - u, kb = u;
  if (d < 0.9995) {
    const theta = Math.acos(Math.min(1, d));
    const sin = Math.sin(theta);
    ka = Math.sin((1 - u) * theta) / sin;
    kb = Math.sin(u * theta) / sin;
  }
  out[o] = ax * ka + bx * kb; out[o + 1] = ay * ka + by * kb; out[o + 2] = az * ka + bz * kb; out[o + 3] = aw * ka + bw * kb;
}
