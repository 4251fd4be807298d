/**
 * The components render in Node (react-dom/server, no DOM): the editor over a library tree
 * and over an event, with statuses and diagnostics, the palette, the timeline and the
 * characters' states, each with the data-testids the browser tests select by. Interaction is
 * tested in the browser (Playwright); this catches a component that throws or loses its ids.
 */
import { createElement } from 'react';
import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { diagnostic } from '../../../src/core/diagnostics/index.ts';
import { ActorStates } from '../../../src/editor/behavior/actor-states.tsx';
import { BehaviorEditor } from '../../../src/editor/behavior/behavior-editor.tsx';
import { BehaviorPalette } from '../../../src/editor/behavior/behavior-palette.tsx';
import { StatusTimeline } from '../../../src/editor/behavior/status-timeline.tsx';
import { LIBRARY_EVENTS, libraryTree, registry } from './fixtures.ts';

const noop = (): void => {};

describe('rendering without a DOM', () => {
  it('renders a tree with its nodes, statuses and a diagnostic on the node it concerns', () => {
    const html = renderToStaticMarkup(createElement(BehaviorEditor, {
      document: { kind: 'tree', tree: libraryTree('conversation') }, registry, onChange: noop,
      diagnostics: [diagnostic('behavior/bad-argument', ['root', 'children', 2, 'args', 'count'], 'count is wrong')],
      statuses: { root: 'running', 'root/0': 'success', 'root/1': 'running' },
    }));
    for (const id of ['bt-editor', 'bt-palette', 'bt-tree-header', 'bt-node-root', 'bt-node-root/2/0/1/2', 'bt-node-diag-root/2', 'bt-node-delete-root/1', 'bt-tree-inspector', 'bt-param-name-turns', 'bt-palette-parallel']) {
      expect(html, id).toContain(`data-testid="${id}"`);
    }
    expect(html).toContain('count is wrong');
    expect(html).toMatch(/bt-status-running bt-running-path/);
  });

  it('renders an event with one row per role and its inspector', () => {
    const event = LIBRARY_EVENTS.find((e) => e.doc.id === 'conversation')?.doc;
    if (event === undefined) throw new Error('no conversation event');
    const html = renderToStaticMarkup(createElement(BehaviorEditor, {
      document: { kind: 'event', event, tree: libraryTree('conversation') }, registry, onChange: noop,
      actors: [{ actor: 'ann', state: 'inEvent', instance: 'conversation#1', event: 'conversation#1', since: 2 }],
    }));
    for (const id of ['bt-event-header', 'bt-role-a', 'bt-role-b', 'bt-event-arg-turns', 'bt-event-inspector', 'bt-event-priority', 'bt-actor-ann']) {
      expect(html, id).toContain(`data-testid="${id}"`);
    }
  });

  it('renders the palette, the timeline and the characters\' states on their own', () => {
    expect(renderToStaticMarkup(createElement(BehaviorPalette, { registry }))).toContain('data-testid="bt-palette-group-actions"');
    const log = [{ kind: 'event' as const, time: 1, event: 'e#1', status: 'running' as const }, { time: 2, tree: 'e#1', path: 'root', status: 'success' as const }];
    const timeline = renderToStaticMarkup(createElement(StatusTimeline, { log, time: 1.5, onTime: noop }));
    expect(timeline).toContain('data-testid="bt-timeline-slider"');
    expect(timeline).toContain('data-testid="bt-timeline-marker-0"');
    expect(timeline).toContain('1.50 s');
    expect(renderToStaticMarkup(createElement(ActorStates, { actors: [] }))).toContain('data-testid="bt-actors"');
  });
});
