import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { OVERLAY_NAMES } from '../../../src/editor/viewer/overlay.ts';
import { Viewport } from '../../../src/editor/viewer/viewport.tsx';
import type { SceneDocument, SceneSimulation } from '../../../src/runtime/scene/index.ts';
import { exampleScene, runScene } from './fixtures.ts';

describe('<Viewport> (rendered to HTML in Node: the WebGL viewport is made in an effect, in the browser)', () => {
  let sim: SceneSimulation, doc: SceneDocument;
  beforeAll(async () => { ({ sim, doc } = await runScene(exampleScene('conversation'))); });
  afterAll(() => sim.dispose());

  it('has the canvas, the speech layer and one toggle per overlay, each with its test id', () => {
    const html = renderToString(createElement(Viewport, { sim, doc }));
    for (const id of ['viewport', 'viewport-canvas', 'viewport-labels', ...OVERLAY_NAMES.map((n) => `viewport-overlay-${n}`)]) {
      expect(html).toContain(`data-testid="${id}"`);
    }
  });

  it('shows which overlays are on: the defaults, or what the overlays prop says', () => {
    const pressed = (html: string, name: string) => new RegExp(`aria-pressed="true"[^>]*data-testid="viewport-overlay-${name}"`).test(html);
    const plain = renderToString(createElement(Viewport, { sim, doc }));
    expect(OVERLAY_NAMES.filter((n) => pressed(plain, n))).toEqual(['speech', 'held']);
    const shown = renderToString(createElement(Viewport, { sim, doc, overlays: { shadows: true, paths: true, speech: false }, onOverlayChange: () => {} }));
    expect(OVERLAY_NAMES.filter((n) => pressed(shown, n))).toEqual(['shadows', 'paths', 'held']);
  });
});
