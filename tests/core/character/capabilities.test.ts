import { describe, expect, test } from 'vitest';
import { CapabilityBindingsSchema, CapabilityRunner, validateCapabilities } from '../../../src/core/character/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, type ChoreographerType, type Message } from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { createReferenceHumanoid, namedMask } from '../../../src/core/skeleton/index.ts';
import { z } from '../../../src/core/zod.ts';

/** A gesture stand-in: `play` starts a 3-frame clip, then it broadcasts `ended` and reports done. */
const fakeGesture: ChoreographerType<Record<string, never>> = {
  type: 'fakeGesture', kind: 'generator', paramsSchema: z.strictObject({}),
  messages: { play: z.strictObject({ clip: z.string() }), stop: z.strictObject({}) },
  defaultJoints: (s) => namedMask(s, 'upperBody'),
  create() {
    const state = { left: 0, clip: '', status: 'idle', received: [] as Message[] };
    const ended: Message = { type: 'ended' };
    return {
      state,
      receive(m) {
        state.received.push(m);
        if (m.type === 'play') { state.clip = (m.data as { clip: string }).clip; state.left = 3; state.status = 'playing'; }
        if (m.type === 'stop') { state.left = 0; state.status = 'idle'; }
      },
      update(frame) {
        if (state.left > 0 && --state.left === 0) { state.status = 'done'; frame.bus.broadcast(ended); }
      },
      status: () => state.status,
    };
  },
};
const registry = createPoseNodeRegistry(createChoreographerRegistry([fakeGesture]), [], []);
const graph: PoseGraphDef = {
  kind: 'posegraph', schemaVersion: 1, params: { wg: { default: 0.001, rate: 1000 } },
  nodes: [{ id: 'gesture', type: 'choreographer', choreographer: 'fakeGesture' }, { id: 'out', type: 'output' }],
  edges: [{ from: 'gesture', to: 'out' }],
};
const bindings = CapabilityBindingsSchema.parse({
  Gesture: {
    args: { name: 'string' },
    start: [{ send: { to: 'gesture', type: 'play', data: { clip: '$name' } } }, { raise: 'wg' }],
    on: [{ broadcast: 'ended', do: [{ lower: 'wg' }] }],
    stop: [{ send: { to: 'gesture', type: 'stop' } }, { lower: 'wg' }],
    report: 'gesture', succeedOn: ['done'], failOn: ['failed'],
  },
});

describe('capability bindings', () => {
  test('a binding sends its messages with arguments, raises and lowers its weight, and reports the outcome', () => {
    const skeleton = createReferenceHumanoid();
    const c = createCoordinator(compilePoseGraph(graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]) });
    const body = new CapabilityRunner(c, bindings);
    const rng = { next: () => 0 };
    const root = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
    const step = (f: number) => { c.update({ dt: 1 / 60, time: f / 60, frame: f }, root, rng); body.update(); };
    expect(body.start('Gesture', { name: 'wave' })).toEqual([]);
    expect(c.getParamTarget('wg')).toBeCloseTo(0.999, 9);
    step(0); step(1);
    expect(body.outcome('Gesture')).toBe('running');
    const state = c.snapshot().nodeStates[0] as { received: Message[] };
    expect(state.received).toEqual([{ type: 'play', data: { clip: 'wave' } }]);
    step(2); step(3); step(4); // done at frame 3, the broadcast delivered at frame 4
    expect(body.outcome('Gesture')).toBe('success');
    expect(c.getParamTarget('wg')).toBeCloseTo(0.001, 9);
    // A second start while the status still says "done" from the first: the next frame delivers it.
    expect(body.start('Gesture', { name: 'nod' })).toEqual([]);
    step(5);
    expect(body.outcome('Gesture')).toBe('running');
    for (let f = 6; f < 10; f++) step(f);
    expect(body.outcome('Gesture')).toBe('success');
    // A snapshot taken mid-gesture, restored, ends the same way.
    expect(body.start('Gesture', { name: 'shrug' })).toEqual([]);
    step(10);
    const snap = body.snapshot(), coord = c.snapshot();
    step(11); step(12); step(13);
    expect(body.outcome('Gesture')).toBe('success');
    body.restore(snap); c.restore(coord);
    expect(body.outcome('Gesture')).toBe('running');
    step(11); step(12); step(13);
    expect(body.outcome('Gesture')).toBe('success');
    expect(c.getParamTarget('wg')).toBeCloseTo(0.001, 9);
    expect(body.start('Gesture', {})[0].code).toBe('capability/bad-argument');
    expect(body.start('Fly')[0].code).toBe('capability/unknown');
    expect(body.stop('Gesture')).toEqual([]);
    expect(body.outcome('Gesture')).toBe('idle');
  });

  test('validation names unknown nodes, messages, parameters and arguments', () => {
    const bad = CapabilityBindingsSchema.parse({
      X: {
        start: [{ send: { to: 'nobody', type: 'play' } }, { send: { to: 'gesture', type: 'dance', data: { a: '$who' } } }, { raise: 'wq' }],
        on: [{ status: { node: 'ghost', is: 'done' }, do: [] }],
      },
    });
    const codes = validateCapabilities(bad, graph, registry).map((d) => d.code);
    expect(codes).toEqual(['capability/unknown-node', 'capability/unknown-message', 'capability/unknown-arg', 'capability/unknown-param', 'capability/unknown-node']);
    expect(validateCapabilities(bindings, graph, registry)).toEqual([]);
  });
});
