/** Trees shared by the scheduler tests (validated against the standard node registry). */
import type { TreeNodeDef } from '../../../src/behavior/tree/index.ts';
import { tree } from './fixtures.ts';

const actor = { type: 'actor' };
const gesture = (name: string, who?: string): TreeNodeDef => ({ type: 'gesture', args: who !== undefined ? { name, actor: who } : { name } });

export const LIB = {
  /** Personal: reach (60 ticks, a 6-tick fade when stopped), forever. */
  reacher: tree('reacher', { type: 'loop', children: [{ type: 'reachFor', args: { target: [1, 1, 1] } }] }),
  /** Personal: a 10-tick gesture, forever. */
  fidget: tree('fidget', { type: 'loop', children: [gesture('fidget')] }),
  /** Personal: gestures in a weighted random order, forever. */
  moody: tree('moody', { type: 'loop', children: [{ type: 'weightedSelector', args: { weights: [1, 1, 1, 1] }, children: ['a', 'b', 'c', 'd'].map((n) => gesture(n)) }] }),
  /** Event: a waves, then b nods (20 ticks). */
  pair: tree('pair', { type: 'sequence', children: [gesture('wave', '$a'), gesture('nod', '$b')] }, { a: actor, b: actor }),
  /** Event: a reaches (60 ticks) while b waits. */
  reachPair: tree('reachPair', { type: 'parallel', args: { policy: 'all' }, children: [{ type: 'reachFor', args: { target: [0, 1, 1], actor: '$a' } }, { type: 'wait', args: { duration: 1 } }] }, { a: actor, b: actor }),
  /** Event: one actor holds still for `d` seconds. */
  hold: tree('hold', { type: 'wait', args: { duration: '$d' } }, { a: actor, d: { type: 'number', default: 1 } }),
  /** Event over three actors: 3 seconds. */
  trio: tree('trio', { type: 'wait', args: { duration: 3 } }, { a: actor, b: actor, c: actor }),
};
