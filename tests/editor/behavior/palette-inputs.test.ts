/**
 * The palette (every registry type once, grouped: composites, decorators, actions by
 * capability, other leaves; ports with their types; search), the argument text fields
 * (typed text to values and back), diagnostics cut to one document, and the monitor's
 * colours on a canvas (statuses, the running path on nodes and edges), the inspector's
 * argument fields.
 */
import { describe, expect, it } from 'vitest';
import type { ArgJson, PortType } from '../../../src/behavior/tree/index.ts';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { withStatuses } from '../../../src/editor/behavior/flow-status.ts';
import { HEADER_ID } from '../../../src/editor/behavior/flow-types.ts';
import { fittingParams, portFields } from '../../../src/editor/behavior/inspector-model.ts';
import { diagnosticsUnder, worstSeverity } from '../../../src/editor/behavior/node-diagnostics.ts';
import { filterPalette, paletteGroups } from '../../../src/editor/behavior/palette.ts';
import { formatPortInput, parsePortInput } from '../../../src/editor/behavior/port-input.ts';
import { treeToFlow } from '../../../src/editor/behavior/tree-to-flow.ts';
import { libraryTree, makeTree, registry } from './fixtures.ts';

describe('the palette', () => {
  const groups = paletteGroups(registry);

  it('lists every node type once, in its group', () => {
    expect(groups.map((g) => g.label)).toEqual(['Composites', 'Decorators', 'Actions', 'Leaves']);
    const all = groups.flatMap((g) => g.items.map((i) => i.type));
    expect([...all].sort()).toEqual(Object.keys(registry).sort());
    expect(groups[0].items.map((i) => i.type)).toContain('parallel');
    expect(groups[1].items.every((i) => i.children === 1)).toBe(true);
    expect(groups[3].items.map((i) => i.type).sort()).toEqual(['condition', 'subtree', 'wait']);
  });

  it('orders actions by capability and shows each port with its type', () => {
    const actions = groups[2].items;
    expect(actions.map((a) => a.capability)).toEqual([...actions.map((a) => a.capability)].sort());
    const parallel = groups[0].items.find((i) => i.type === 'parallel');
    expect(parallel?.ports).toEqual([{ name: 'policy', typeText: 'enum all|any', required: true, description: 'all or any' }]);
    const gesture = actions.find((a) => a.type === 'gesture');
    expect(gesture?.ports.map((p) => `${p.name}: ${p.typeText}${p.required ? '!' : ''}`)).toEqual(['name: string (clip)!', 'actor: actor']);
    expect(groups[1].items.find((i) => i.type === 'loop')?.ports[0].typeText).toBe('integer 1..1000000000');
  });

  it('filters by type, capability, description or port name', () => {
    expect(filterPalette(groups, 'GAZE').flatMap((g) => g.items.map((i) => i.type))).toEqual(['gazeAt']);
    expect(filterPalette(groups, 'policy').flatMap((g) => g.items.map((i) => i.type))).toEqual(['parallel']);
    expect(filterPalette(groups, '  ')).toEqual(groups);
    expect(filterPalette(groups, 'zzz')).toEqual([]);
  });
});

describe('argument fields', () => {
  it('reads text as the value the port type wants', () => {
    expect(parsePortInput('2.5', 'number')).toEqual({ ok: true, value: 2.5 });
    expect(parsePortInput('1, 0, -2', 'point')).toEqual({ ok: true, value: [1, 0, -2] });
    expect(parsePortInput('[1 0 2]', 'target')).toEqual({ ok: true, value: [1, 0, 2] });
    expect(parsePortInput('ann', 'target')).toEqual({ ok: true, value: 'ann' });
    expect(parsePortInput('1,1,2', 'numbers')).toEqual({ ok: true, value: [1, 1, 2] });
    expect(parsePortInput('true', 'boolean')).toEqual({ ok: true, value: true });
    expect(parsePortInput('{"x": "$a"}', 'record')).toEqual({ ok: true, value: { x: '$a' } });
    expect(parsePortInput(' hello there ', 'string')).toEqual({ ok: true, value: 'hello there' });
    expect(parsePortInput('$turns', 'number')).toEqual({ ok: true, value: '$turns' });
    expect(parsePortInput('', 'number')).toEqual({ ok: true, value: undefined });
  });

  it('refuses text it cannot read, with a reason', () => {
    for (const [text, type] of [['abc', 'number'], ['1, 2', 'point'], ['1, 2', 'target'], ['yes', 'boolean'], ['[1]', 'record'], ['$1x', 'string'], ['1, x', 'numbers']] as const) {
      const r = parsePortInput(text, type);
      expect(r.ok, `${text} as ${type}`).toBe(false);
      expect(!r.ok && r.reason.length).toBeGreaterThan(0);
    }
  });

  it('writes values back as text that reads as the same value', () => {
    const cases: [ArgJson, PortType][] = [[3, 'number'], [[1, 0, 2], 'point'], [[0.5, 2], 'numbers'], [false, 'boolean'], [{ a: 1 }, 'record'], ['$p', 'actor']];
    for (const [value, type] of cases) {
      expect(parsePortInput(formatPortInput(value), type)).toEqual({ ok: true, value });
    }
    expect(formatPortInput(undefined)).toBe('');
  });
});

describe('diagnostics for one document', () => {
  it('keeps those under a prefix, with the prefix cut', () => {
    const ds = [
      diagnostic('behavior/bad-argument', ['trees', 2, 'root', 'args', 'x'], 'a'),
      diagnostic('behavior/bad-argument', ['trees', 1, 'root'], 'b'),
      diagnostic('scene/unknown-reference', ['events', 0, 'tree'], 'c'),
    ];
    expect(diagnosticsUnder(ds, ['trees', 2]).map((d) => [d.message, d.path])).toEqual([['a', ['root', 'args', 'x']]]);
    expect(worstSeverity(ds)).toBe('error');
    expect(worstSeverity([])).toBeNull();
  });
});

describe('statuses on the canvas', () => {
  it('colours every tree node, idle where the map is silent, and marks the running path on nodes and edges', () => {
    const flow = treeToFlow(libraryTree('conversation'), registry);
    const shown = withStatuses(flow, { root: 'running', 'root/0': 'success', 'root/1': 'running', 'root/1/0': 'running', 'root/1/1': 'failure', 'root/2/0': 'running' });
    const data = Object.fromEntries(shown.nodes.filter((n) => n.type === 'behaviorNode').map((n) => [n.id, [n.data.status, n.data.onRunningPath, n.className]]));
    expect(data.root).toEqual(['running', true, 'bt-status-running bt-running-path']);
    expect(data['root/0']).toEqual(['success', false, 'bt-status-success']);
    expect(data['root/1/1']).toEqual(['failure', false, 'bt-status-failure']);
    expect(data['root/2']).toEqual(['idle', false, 'bt-status-idle']);
    expect(data['root/2/0']).toEqual(['running', false, 'bt-status-running']);
    const animated = shown.edges.filter((e) => e.animated).map((e) => e.id);
    expect(animated).toEqual([`${HEADER_ID}->root`, 'root->root/1', 'root/1->root/1/0']);
    expect(flow.nodes.every((n) => n.className === undefined)).toBe(true);
    const again = withStatuses(shown, {});
    expect(again.nodes.find((n) => n.id === 'root')?.className).toBe('bt-status-idle');
  });
});

describe('the inspector\'s fields', () => {
  it('lists every declared port, then unknown arguments, with fitting $names and their diagnostics', () => {
    const tree = makeTree({ type: 'sequence', children: [{ type: 'goTo', args: { target: '$spot', speed: 2 } }] }, {
      spot: { type: 'point' }, who: { type: 'actor' }, n: { type: 'number' }, thing: { type: 'object' },
    });
    const fields = portFields(tree, registry, [0], [{ code: 'behavior/bad-argument', severity: 'error', message: 'no speed', port: 'speed', field: ['args', 'speed'] }]);
    expect(fields.map((f) => [f.port, f.typeText, f.required, f.text, f.params.join(' '), f.diagnostics.length])).toEqual([
      ['target', 'target', true, '$spot', '$spot $who $thing', 0],
      ['actor', 'actor', false, '', '$who', 0],
      ['speed', 'unknown argument', false, '2', '$spot $who $n $thing', 1],
    ]);
    expect(portFields(makeTree({ type: 'parallel' }), registry, [])[0].values).toEqual(['all', 'any']);
    expect(fittingParams(tree, 'number')).toEqual(['$n']);
    expect(portFields(tree, registry, [5])).toEqual([]);
  });
});
