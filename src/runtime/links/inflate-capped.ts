/**
 * Raw-deflate inflation with a hard cap on the output, so that a small deflate bomb in a link
 * never allocates much more than the cap. fflate's streaming `Inflate` inflates everything it
 * is given in one push, so the input is pushed in small slices: deflate expands at most about
 * 1032:1, so one slice of INPUT_SLICE bytes yields at most about 264 KiB before the byte count
 * in `ondata` is checked again. Slices this small also keep fflate's rolling output window
 * under its 1 MiB reset size, so a refused 50 MB bomb allocates about 8 MB in all (1 KiB
 * slices: up to 28 MB of garbage).
 */
import { Inflate } from 'fflate';

/** Compressed bytes pushed per step (a 4 MB scene inflates in about 0.1-0.2 s on Node 20). */
export const INPUT_SLICE = 256;

/** The outcome of `inflateCapped`; `produced` counts the bytes inflated before it stopped. */
export type InflateCappedResult =
  | { ok: true; bytes: Uint8Array; produced: number }
  | { ok: false; reason: 'too-large'; produced: number }
  | { ok: false; reason: 'inflate'; produced: number; message: string };

/**
 * Inflates raw deflate `data`, refusing (`too-large`) as soon as the output passes `maxBytes`;
 * an output of exactly `maxBytes` is accepted. Corrupt or truncated data is `inflate`.
 */
export function inflateCapped(data: Uint8Array, maxBytes: number): InflateCappedResult {
  const chunks: Uint8Array[] = [];
  let produced = 0;
  let over = false;
  const inflater = new Inflate((chunk) => {
    produced += chunk.length;
    if (produced > maxBytes) over = true;
    else if (chunk.length > 0) chunks.push(chunk);
  });
  if (data.length === 0) return { ok: false, reason: 'inflate', produced, message: 'no data' };
  try {
    for (let i = 0; i < data.length && !over; i += INPUT_SLICE) {
      const end = Math.min(i + INPUT_SLICE, data.length);
      inflater.push(data.subarray(i, end), end === data.length);
    }
  } catch (e) {
    if (over) return { ok: false, reason: 'too-large', produced };
    return { ok: false, reason: 'inflate', produced, message: e instanceof Error ? e.message : String(e) };
  }
  if (over) return { ok: false, reason: 'too-large', produced };
  return { ok: true, bytes: concat(chunks, produced), produced };
}

/** Joins chunks into one array of `length` bytes. */
export function concat(chunks: readonly Uint8Array[], length: number): Uint8Array {
  if (chunks.length === 1 && chunks[0].length === length) return chunks[0];
  const out = new Uint8Array(length);
  let o = 0;
  for (let i = 0; i < chunks.length; i++) { out.set(chunks[i], o); o += chunks[i].length; }
  return out;
}
