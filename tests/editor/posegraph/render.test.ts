import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { ParamSliders } from '../../../src/editor/posegraph/param-sliders.tsx';
import { PoseGraphEditor } from '../../../src/editor/posegraph/pose-graph-editor.tsx';
import { defaultGraph, registry, skeleton } from './fixtures.ts';

describe('components', () => {
  // React Flow draws nodes only once it has measured them in a browser; the rest renders here
  it('render the editor to HTML in Node: toolbar, palette and canvas, each with its test id', () => {
    const html = renderToString(createElement(PoseGraphEditor, { graph: defaultGraph(), registry, skeleton, onChange: () => {} }));
    for (const id of ['pg-editor', 'pg-auto-layout', 'pg-derive', 'pg-copy', 'pg-paste', 'pg-delete', 'pg-palette', 'pg-canvas']) {
      expect(html).toContain(`data-testid="${id}"`);
    }
    for (const type of registry.choreographers.types()) expect(html).toMatch(new RegExp(`data-testid="pg-palette-(generators|transformers)-${type}"`));
  });

  it('render one slider per parameter', () => {
    const html = renderToString(createElement(ParamSliders, { params: defaultGraph().params, onParam: () => {} }));
    for (const name of Object.keys(defaultGraph().params)) expect(html).toContain(`data-testid="pg-param-${name}"`);
  });
});
