import { describe, expect, it } from 'vitest';
import { DIAGNOSTIC_CATALOGUE } from '../../../src/core/diagnostics/index.ts';
import { validatePoseGraph } from '../../../src/core/posegraph/index.ts';
import { checkConnection, refusalDiagnostic, type ConnectionEnds } from '../../../src/editor/posegraph/connection-rules.ts';
import { connectTransaction } from '../../../src/editor/posegraph/edge-edits.ts';
import { applyGraphChanges } from '../../../src/editor/posegraph/graph-change.ts';
import { defaultGraph, makeGraph, registry } from './fixtures.ts';

const c = (source: string, target: string): ConnectionEnds => ({ source, target, sourceHandle: 'out', targetHandle: 'in' });

/** A small valid graph: loco and gesture into a blend, then gaze (a transformer), a smooth filter, a probe, the output. */
function chain() {
  return makeGraph(
    ['loco:locomotion', 'gest:gesture', 'mix:blend', 'gaze:gaze', 'f:filter=smooth', 'p:probe=distance', 'out:output', 'lone:reach', 'free:blend'],
    ['loco>mix[0.5]', 'gest>mix[0.5]', 'mix>gaze', 'gaze>f', 'f>p', 'p>out'],
  );
}

function rule(graph: ReturnType<typeof chain>, ends: ConnectionEnds): string {
  const check = checkConnection(graph, registry, ends);
  return check.ok ? 'ok' : check.rule;
}

describe('checkConnection', () => {
  it('accepts a new input into a blend and the first input into a transformer', () => {
    const graph = chain();
    expect(checkConnection(graph, registry, c('loco', 'free'))).toEqual({ ok: true });
    expect(checkConnection(graph, registry, c('mix', 'lone'))).toEqual({ ok: true });
    expect(checkConnection(graph, registry, c('gaze', 'free'))).toEqual({ ok: true });
  });

  it('refuses a self-loop', () => {
    expect(rule(chain(), c('mix', 'mix'))).toBe('self-loop');
  });

  it('refuses an edge that would close a cycle, however long', () => {
    const graph = chain();
    expect(rule(graph, c('gaze', 'mix'))).toBe('cycle');
    expect(rule(graph, c('p', 'mix'))).toBe('cycle');
    const check = checkConnection(graph, registry, c('p', 'mix'));
    expect(check.ok ? '' : check.reason).toContain('cycle');
  });

  it('refuses a second input into a transformer, a filter, a probe and the output', () => {
    const graph = chain();
    expect(rule(graph, c('loco', 'gaze'))).toBe('second-input');
    expect(rule(graph, c('loco', 'f'))).toBe('second-input');
    expect(rule(graph, c('loco', 'p'))).toBe('second-input');
    expect(rule(graph, c('loco', 'out'))).toBe('second-input');
    const check = checkConnection(graph, registry, c('loco', 'gaze'));
    expect(check.ok ? '' : check.reason).toBe('transformer "gaze" takes one input and has one already (from "mix")');
  });

  it('refuses any input into a generator', () => {
    const graph = chain();
    expect(rule(graph, c('mix', 'gest'))).toBe('generator-input');
    expect(rule(graph, c('free', 'loco'))).toBe('generator-input');
  });

  it('refuses a duplicate of an existing edge', () => {
    expect(rule(chain(), c('loco', 'mix'))).toBe('duplicate-edge');
  });

  it('refuses an edge out of the output and an end that names no node', () => {
    const graph = chain();
    expect(rule(graph, c('out', 'free'))).toBe('output-source');
    expect(rule(graph, c('nobody', 'free'))).toBe('unknown-node');
    expect(rule(graph, c('loco', 'nobody'))).toBe('unknown-node');
  });

  it('treats a choreographer of an unknown type as taking one input', () => {
    const graph = makeGraph(['a:locomotion', 'b:sit', 'x:nosuch'], ['a>x']);
    expect(rule(graph, c('b', 'x'))).toBe('second-input');
    expect(rule(makeGraph(['a:locomotion', 'x:nosuch'], []), c('a', 'x'))).toBe('ok');
  });

  it('only accepts connections that keep the default graph free of new diagnostics', () => {
    const graph = defaultGraph();
    const ids = graph.nodes.map((n) => n.id);
    let accepted = 0;
    for (const from of ids) {
      for (const to of ids) {
        const check = checkConnection(graph, registry, c(from, to));
        if (!check.ok) continue;
        accepted++;
        const result = connectTransaction(graph, registry, c(from, to));
        expect(result.ok).toBe(true);
        if (!result.ok) continue;
        const after = applyGraphChanges(graph, result.transaction.changes);
        const codes = validatePoseGraph(after, registry).diagnostics.map((d) => d.code);
        expect(codes, `${from} -> ${to}`).toEqual([]);
      }
    }
    // the blends take new inputs; everything else in the default graph is full already
    expect(accepted).toBeGreaterThan(10);
  });
});

describe('refusalDiagnostic', () => {
  it('is an editor/connection-refused warning that carries the reason', () => {
    const graph = chain();
    const check = checkConnection(graph, registry, c('loco', 'gaze'));
    if (check.ok) throw new Error('expected a refusal');
    const d = refusalDiagnostic(c('loco', 'gaze'), check);
    expect(d.code).toBe('editor/connection-refused');
    expect(d.severity).toBe(DIAGNOSTIC_CATALOGUE['editor/connection-refused'].severity);
    expect(d.message).toBe(`cannot connect "loco" to "gaze": ${check.reason}`);
  });

  it('keeps connectTransaction from making a refused edge', () => {
    const result = connectTransaction(chain(), registry, c('gaze', 'mix'));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.reason).toContain('cycle');
  });
});
