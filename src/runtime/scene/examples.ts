/**
 * The example scenes of public/assets/scenes, as code (scripts/build-scenes.ts writes them):
 * - `plaza`: the determinism scene of issue 7: eleven characters wandering on a Recast
 *   navmesh around two obstacles (random choices: weighted selectors), a conversation when
 *   two of them meet (a proximity trigger), a phone call (a time trigger) and a ball thrown
 *   at a twelfth, standing (a ragdoll impulse, and its `hit` message starts a flinch).
 * - `conversation`: the paper's Figure 7: two characters meet, face and trade gestures.
 * - `theatre`: eight characters find free seats in a row of ten.
 * Inputs are passed in (the default character type, the library trees and events as JSON),
 * so this module reads no files.
 */
import { theatreRow } from '../../behavior/objects/index.ts';
import type { SceneDocumentInput } from './schema.ts';

/** The documents the examples are made of. */
export interface ExampleSources {
  readonly characterType: unknown;
  /** The library trees with these ids, as documents. */
  trees(ids: readonly string[]): unknown[];
  /** A library event definition by file name. */
  event(name: string): unknown;
}

type Doc = SceneDocumentInput;
const round = (x: number) => Math.round(x * 100) / 100;

/** Character `i` of `n` on a ring of radius r, facing the centre. */
function onRing(i: number, n: number, r: number): { position: [number, number, number]; heading: number } {
  const a = (2 * Math.PI * i) / n;
  return { position: [round(r * Math.sin(a)), 0, round(r * Math.cos(a))], heading: round(a + Math.PI) };
}

/** Builds every example scene by file name (without .json). */
export function exampleScenes(src: ExampleSources): Record<string, Doc> {
  const type = src.characterType as Doc['characterTypes'][number];
  const base = { kind: 'adapt-scene' as const, schemaVersion: 2 as const, characterTypes: [type] };
  const env = (half: number, navigator: 'recast' | 'simple', boxes: { center: [number, number, number]; size: [number, number, number] }[] = []) =>
    ({ navigator, ground: { min: [-half, -half] as [number, number], max: [half, half] as [number, number] }, boxes });

  const names = ['ann', 'bob', 'cat', 'dan', 'eve', 'fay', 'gus', 'hal', 'ivy', 'jon', 'kim', 'lou'];
  const plaza: Doc = {
    ...base, seed: 2014, title: 'Plaza',
    description: 'Eleven characters wander between points of their own quarter; ann and bob talk when they meet, kim takes a phone call at 6 s, and a ball hits cat, who stands idling, at 3 s (a ragdoll reaction, then a flinch).',
    environment: env(12, 'recast', [{ center: [3, 0.5, 3], size: [1.5, 1, 1.5] }, { center: [-3, 0.5, -2], size: [1, 1, 2] }]),
    characters: names.map((id, i) => {
      const { position, heading } = onRing(i, names.length, 6);
      const sx = position[0] >= 0 ? 1 : -1, sz = position[2] >= 0 ? 1 : -1;
      const q = (a: number, b: number): [number, number, number] => [round(sx * a), 0, round(sz * b)];
      return {
        id, type: type.id, position, heading, nav: { goals: [] }, tags: i % 3 === 0 ? ['friend'] : [],
        // cat stands (idles) where the ball will find it; the others wander in their quarter
        personal: id === 'cat' ? { tree: 'idle' }
          : { tree: 'wander', args: { p1: q(2, 6), p2: q(6, 6), p3: q(6, 2), p4: q(3, 8), pause: 0.5 + (i % 4) * 0.25 } },
      };
    }),
    trees: [...src.trees(['wander', 'wander-step', 'idle', 'conversation', 'phone-call']), {
      kind: 'behavior-tree', schemaVersion: 1, id: 'flinch', description: 'After a hit: a short pause, then a shrug.',
      params: { actor: { type: 'actor' }, point: { type: 'point', default: [0, 0, 0] }, impulse: { type: 'point', default: [0, 0, 0] } },
      root: { type: 'sequence', children: [{ type: 'wait', args: { duration: 0.4 } }, { type: 'gesture', args: { name: 'shrug', actor: '$actor' } }] },
    }] as Doc['trees'],
    events: [src.event('conversation'), src.event('phone-call')] as Doc['events'],
    triggers: [
      { id: 'ann-meets-bob', kind: 'proximity', a: 'ann', b: 'bob', distance: 4, bindA: 'a', bindB: 'b',
        event: { id: 'conversation', tree: 'conversation', priority: 10, args: { meetA: [0.6, 0, 7.5], meetB: [1.8, 0, 7.5], turns: 2 } } },
      { id: 'kim-phone', kind: 'time', at: 6, event: { id: 'phone-call', tree: 'phone-call', priority: 15, bindings: [{ param: 'callee', actor: 'kim' }] } },
      { id: 'on-hit', kind: 'message', name: 'hit', repeat: true, event: { id: 'flinch', tree: 'flinch', priority: 40 } },
    ],
    // thrown level at 8 m/s from 3 m on cat's -x side, chest high: it drops ~0.7 m on the way
    throws: [(() => { const at = onRing(2, names.length, 6).position; return { at: 3, ball: { id: 'ball', from: [round(at[0] - 3), 1.6, at[2]] as [number, number, number], velocity: [8, 0, 0] as [number, number, number] } }; })()],
    camera: { position: [0, 14, 16], target: [0, 0, 0], fov: 45 },
  };

  const conversation: Doc = {
    ...base, seed: 7, title: 'Conversation (Figure 7)',
    description: 'The paper\'s Figure 7: two characters walk to a meeting point, face each other and alternate gestures, then idle.',
    environment: env(8, 'simple'),
    characters: [
      { id: 'ann', type: type.id, position: [-3, 0, -1], heading: 1.2, nav: { goals: [] }, personal: { tree: 'idle' } },
      { id: 'bob', type: type.id, position: [3, 0, 1], heading: -1.9, nav: { goals: [] }, personal: { tree: 'idle' } },
    ],
    trees: src.trees(['idle', 'conversation']) as Doc['trees'],
    events: [src.event('conversation')] as Doc['events'],
    triggers: [{ id: 'start', kind: 'time', at: 0.5, event: { id: 'conversation', tree: 'conversation', priority: 10, args: { meetA: [-0.6, 0, 0], meetB: [0.6, 0, 0], turns: 3 }, bindings: [{ param: 'a', actor: 'ann' }, { param: 'b', actor: 'bob' }] } }],
    camera: { position: [0, 2.5, 6], target: [0, 1, 0], fov: 45 },
  };

  const sitters = names.slice(0, 8);
  const theatre: Doc = {
    ...base, seed: 11, title: 'Theatre',
    description: 'Eight characters each find a free seat in a row of ten (find-seat: the nearest free seat; a seat is never taken twice).',
    environment: env(10, 'simple'),
    characters: sitters.map((id, i) => ({ id, type: type.id, position: [round(-5.25 + 1.5 * i), 0, -4], heading: 0, nav: { goals: [] } })),
    smartObjects: [theatreRow('row', 10, 0.7, { position: [0, 0, 1], heading: Math.PI })],
    trees: src.trees(['find-seat']) as Doc['trees'],
    events: [src.event('find-seat')] as Doc['events'],
    triggers: sitters.map((id, i) => ({ id: `seat-${id}`, kind: 'time' as const, at: 0.2 + 0.3 * i, event: { id: 'find-seat', tree: 'find-seat', priority: 5, maxWait: 10, args: { seats: 'row' }, bindings: [{ param: 'sitter', actor: id }] } })),
    camera: { position: [0, 4, -9], target: [0, 0.8, 0], fov: 50 },
  };
  return { plaza, conversation, theatre };
}
