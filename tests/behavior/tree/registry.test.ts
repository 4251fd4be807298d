/**
 * The registry is an object passed in: fresh per call, extensible with a node type of one's
 * own (validated and run like the built-in ones); documents round-trip through JSON text.
 */
import { describe, expect, it } from 'vitest';
import {
  behaviorTickTime, createNodeRegistry, createTreeRunner, parseBehaviorTree, serializeBehaviorTree, validateBehaviorTree,
  type NodeTypeRegistry, type NodeTypeSpec,
} from '../../../src/behavior/tree/index.ts';
import { createRng } from '../../../src/core/world/rng.ts';
import { historyOf, makeHarness, makeTree, ScriptedTaskRunner } from './fixtures.ts';

/** A leaf that fails on its `n`th tick. */
const failAfter: NodeTypeSpec = {
  type: 'failAfter', category: 'leaf', description: 'Fails after n ticks',
  ports: { n: { type: 'number', required: true, integer: true, min: 1, description: 'Ticks' } },
  behavior: {
    tick(ctx, node) {
      const st = ctx.state(node);
      st.cursor++;
      return st.cursor >= (ctx.args(node).n as number) ? 'failure' : 'running';
    },
  },
};

describe('node registry', () => {
  it('is a fresh object per call, so extending one leaves the others alone', () => {
    const a = createNodeRegistry();
    const b: NodeTypeRegistry = { ...createNodeRegistry(), failAfter };
    expect(a).not.toBe(createNodeRegistry());
    expect(a.failAfter).toBeUndefined();
    expect(b.failAfter).toBe(failAfter);
  });

  it('validates and runs a custom node type', () => {
    const registry: NodeTypeRegistry = { ...createNodeRegistry(), failAfter };
    const doc = { kind: 'behavior-tree', schemaVersion: 1, id: 'x', root: { type: 'invert', children: [{ type: 'failAfter', args: { n: 4 } }] } };
    expect(validateBehaviorTree(doc, { registry: createNodeRegistry() }).diagnostics.map((d) => d.code)).toEqual(['behavior/unknown-node']);
    const v = validateBehaviorTree(doc, { registry });
    expect(v.ok).toBe(true);
    if (!v.ok) return;
    const r = createTreeRunner(v.tree, { registry, tasks: new ScriptedTaskRunner(), rng: createRng(1) });
    if (!r.ok) throw new Error('runner');
    const statuses: string[] = [];
    for (let i = 0; i < 5; i++) statuses.push(r.runner.tick({ time: behaviorTickTime(i) }));
    expect(statuses).toEqual(['running', 'running', 'running', 'success', 'success']);
    expect(historyOf(r.runner.log, 'root/0')).toEqual(['running@0', 'failure@3']);
  });

  it('refuses argument values that do not fit the parameters', () => {
    const tree = makeTree({ type: 'goTo', args: { target: '$to' } }, { params: { to: { type: 'point' } } });
    const r = createTreeRunner(tree, { registry: createNodeRegistry(), tasks: new ScriptedTaskRunner(), rng: createRng(1), args: { to: 'x', extra: 1 } });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.diagnostics.map((d) => [d.code, d.path])).toEqual([
      ['behavior/bad-argument', ['args', 'extra']], ['behavior/bad-argument', ['args', 'to']],
    ]);
    expect(() => makeHarness(tree)).toThrow(/needs a value for "to"/);
  });
});

describe('JSON text', () => {
  it('round-trips a tree through serialize and parse', () => {
    const tree = makeTree({ type: 'sequence', id: 's', children: [
      { type: 'wait', args: { duration: 0.5 } }, { type: 'goTo', args: { target: '$p' } },
    ] }, { params: { p: { type: 'point', default: [1, 2, 3] } } });
    const text = serializeBehaviorTree(tree);
    const back = parseBehaviorTree(text, { registry: createNodeRegistry() });
    expect(back.ok).toBe(true);
    if (back.ok) {
      expect(back.tree).toEqual(tree);
      expect(serializeBehaviorTree(back.tree)).toBe(text);
    }
  });

  it('gives a schema diagnostic for text that is not JSON', () => {
    const r = parseBehaviorTree('{ nope', { registry: createNodeRegistry() });
    expect(r.diagnostics.map((d) => [d.code, d.path])).toEqual([['behavior/schema', []]]);
  });
});
