/**
 * The editor page's entry (index.html, the app's main page): loads the standard environment (Rapier and Recast
 * WebAssembly), opens the first document (a `#scene=` or `?scene=` link, else the plaza
 * example; a refused link opens a new scene and says why), starts the session and the React
 * app, and plays. A `#scene=` link pasted while the editor is open opens too (or says why
 * not). `?test` installs the Playwright hook (test-hook.ts).
 */
import { createRoot } from 'react-dom/client';
import { sceneParam } from '../../runtime/links/index.ts';
import { isTestMode } from '../../runtime/test-hook.ts';
import { loadStandardEnv } from '../../runtime/scene/index.ts';
import { askRemoteAssets } from './consent-dialog.ts';
import { EditorApp } from './editor-app.tsx';
import { createEditorSession } from './editor-session.ts';
import { loadInitialScene, type SceneSourceIo } from './scene-sources.ts';
import { installEditorTestHook, type StartedEditor } from './test-hook.ts';
import { createUiState } from './ui-state.ts';

function rootElement(): HTMLElement {
  const root = document.getElementById('root');
  if (root === null) throw new Error('[editor] index.html lacks #root');
  return root;
}

async function start(): Promise<StartedEditor> {
  const env = await loadStandardEnv();
  const io: SceneSourceIo = { fetch: (input, init) => fetch(input, init), ask: askRemoteAssets };
  const initial = await loadInitialScene(location.href, env.validation, io);
  const session = createEditorSession({ env, doc: initial.doc, name: initial.name, io, pageUrl: location.href });
  const notices = session.notices.getState();
  if (initial.refused.length > 0) notices.push('error', 'The link opened nothing; a new scene is open instead', initial.refused);
  if (initial.warnings.length > 0) notices.push('warning', `${initial.name} opened with warnings`, initial.warnings);
  const ui = createUiState();
  createRoot(rootElement()).render(<EditorApp session={session} ui={ui} />);
  session.runner.play();
  // a link pasted into the address bar of the open editor changes only the hash
  window.addEventListener('hashchange', () => {
    if (sceneParam(location.hash) !== undefined) void session.openLink(location.hash);
  });
  return { session, ui };
}

const started = start();
started.catch((e: unknown) => {
  const root = rootElement();
  root.textContent = `The editor could not start: ${e instanceof Error ? e.message : String(e)}`;
  root.classList.add('ed-start-failed');
});
if (isTestMode(location.search)) installEditorTestHook(started);
