/**
 * Ready-made smart objects as data: a chair (one seat; `sit` is the paper's Figure 8:
 * approach -> align -> sit -> report; `standUp`), a theatre row (N seats side by side, the
 * same affordances), a door (state `open`; `open`, `close`, `passThrough`: approach the
 * front, wait until open, walk to the back) and a phone (a `holder`; see hand-over.ts).
 * Each returns a plain SmartObjectInput for createObjectWorld.
 */
import type { AffordanceDefSchema, SmartObjectInput } from './schema.ts';
import type { z } from '../../core/zod.ts';

/** An affordance as written. */
export type AffordanceInput = z.input<typeof AffordanceDefSchema>;

/** The chair's sit affordance (Figure 8): walk to the spot seatBack in front of the seat, face the seat's heading, sit on the seat point. */
export const SIT_AFFORDANCE = {
  start: 'approach', reserve: 'seat', hold: 'sitting',
  states: {
    approach: { do: 'GoTo', args: { target: '$seat.approach' }, standFirst: true, onSuccess: 'align', onFailure: 'failed' },
    align: { do: 'Face', args: { target: '$seat.ahead' }, onSuccess: 'sit', onFailure: 'failed' },
    sit: { do: 'SitDown', args: { seat: '$seat.point' }, onSuccess: 'report', onFailure: 'failed' },
    report: { end: 'success' },
    failed: { end: 'failure' },
  },
} satisfies AffordanceInput;

/** Standing up from a seat (the seat is freed once the actor stands). */
export const STAND_UP_AFFORDANCE = {
  start: 'up',
  states: { up: { do: 'StandUp', onSuccess: 'done' }, done: { end: 'success' }, failed: { end: 'failure' } },
} satisfies AffordanceInput;

/** Placement options. */
export interface Placement {
  readonly position?: readonly [number, number, number];
  readonly heading?: number;
  /** The sit clips' seatBack for the characters that use it (sitGeometry), metres. */
  readonly seatBack?: number;
  readonly seatHeight?: number;
}

const place = (p: Placement): Pick<SmartObjectInput, 'position' | 'heading' | 'seatBack' | 'seatHeight'> => ({
  position: [...(p.position ?? [0, 0, 0])] as [number, number, number], heading: p.heading ?? 0,
  ...(p.seatBack === undefined ? {} : { seatBack: p.seatBack }), ...(p.seatHeight === undefined ? {} : { seatHeight: p.seatHeight }),
});

/** A chair: one seat above its position, facing its heading. */
export function chair(id: string, p: Placement = {}): SmartObjectInput {
  return { id, kind: 'chair', ...place(p), affordances: { sit: SIT_AFFORDANCE, standUp: STAND_UP_AFFORDANCE } };
}

/** A theatre row: `n` seats `spacing` metres apart along the row's local x axis, centred on its position. */
export function theatreRow(id: string, n: number, spacing = 0.6, p: Placement = {}): SmartObjectInput {
  const h = p.seatHeight ?? 0.45;
  const seats = Array.from({ length: n }, (_, i) => ({ offset: [(i - (n - 1) / 2) * spacing, h, 0] as [number, number, number] }));
  return { id, kind: 'theatre-row', ...place(p), seats, affordances: { sit: SIT_AFFORDANCE, standUp: STAND_UP_AFFORDANCE } };
}

/** A door: `front` and `back` points `depth` metres before and behind it, state `open`. */
export function door(id: string, p: Placement & { readonly open?: boolean; readonly depth?: number } = {}): SmartObjectInput {
  const d = p.depth ?? 0.8;
  return {
    id, kind: 'door', ...place(p), points: { front: [0, 0, -d], back: [0, 0, d] }, state: { open: p.open ?? false },
    affordances: {
      open: { start: 's', states: { s: { set: { open: true }, then: 'done' }, done: { end: 'success' } } },
      close: { start: 's', states: { s: { set: { open: false }, then: 'done' }, done: { end: 'success' } } },
      passThrough: {
        start: 'approach',
        states: {
          approach: { do: 'GoTo', args: { target: '$object.front' }, onSuccess: 'wait', onFailure: 'failed' },
          wait: { wait: { key: 'open', equals: true }, then: 'through' },
          through: { do: 'GoTo', args: { target: '$object.back' }, onSuccess: 'done', onFailure: 'failed' },
          done: { end: 'success' },
          failed: { end: 'failure' },
        },
      },
    },
  };
}

/** A phone held by `holder`. */
export function phone(id: string, holder: string | null, p: Placement = {}): SmartObjectInput {
  return { id, kind: 'phone', ...place(p), holder };
}
