/**
 * The app rendered to HTML in Node (React Flow and WebGL draw only in a browser; the rest
 * renders here): the top bar, outliner, viewer slot, transport, tabs and inspector, each
 * interactive element with its test id, over a real session. A server render reads each
 * store's initial state (zustand's server snapshot), so no selection and no running scene.
 */
import { IDBFactory } from 'fake-indexeddb';
import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { EditorApp } from '../../../src/editor/app/editor-app.tsx';
import { createEditorSession } from '../../../src/editor/app/editor-session.ts';
import { createUiState } from '../../../src/editor/app/ui-state.ts';
import { manualFrames, PAGE_URL, publicFetch, quietConversation, standardEnv } from './fixtures.ts';

describe('editor app', () => {
  it('renders every part with its test ids, the outliner listing the scene', async () => {
    const env = await standardEnv();
    const session = createEditorSession({
      env, doc: quietConversation(env), name: 'talk.json', pageUrl: PAGE_URL, db: new IDBFactory(), frames: manualFrames(),
      io: { fetch: publicFetch, ask: async () => false },
    });
    const html = renderToString(createElement(EditorApp, { session, ui: createUiState() }));
    for (const id of [
      'editor', 'tb-new', 'tb-open', 'tb-open-input', 'tb-download', 'tb-save-project', 'tb-share', 'tb-undo', 'tb-redo', 'tb-gallery',
      'outline-character-ann', 'outline-character-bob', 'outline-characterType-default-humanoid', 'outline-tree-conversation', 'outline-event-conversation',
      'viewport-slot', 'transport-play', 'transport-pause', 'transport-step', 'transport-reset', 'transport-speed', 'transport-time', 'transport-timeline',
      'tab-posegraph', 'tab-behavior', 'pg-panel', 'pg-editor', 'pg-params', 'pg-type-select', 'inspector', 'insp-empty',
    ]) expect(html, id).toContain(`data-testid="${id}"`);
    session.dispose();
  });
});
