/**
 * The scene page (scene.html): runs a scene document from a share link (`#scene=1.…`), a URL
 * (`?scene=<url>`) or, without either, the plaza example; shows why a scene is refused (each
 * diagnostic at its JSON path) and runs nothing then; asks before a scene that names assets
 * on another origin; makes a share link of what it runs. `?workers=K` picks the pose workers
 * (0: one thread), `?workerTimeout=ms` how long a frame may take before a pose worker is
 * restarted; `?test` installs `window.__adapt` and does not play.
 */
import { jsonPath } from '../../core/diagnostics/index.ts';
import { confirmRemoteAssets, decodeSceneLink, fetchSceneText, sceneLinkUrl, sceneSourceFromLocation, type LinkResult } from '../links/index.ts';
import { createWorld, SceneInvalidError, type AdaptWorld } from './runtime.ts';
import { isTestMode } from '../test-hook.ts';
import { installTestHook } from './test-hook.ts';

const DEFAULT_SCENE = 'assets/scenes/plaza.json';

function el<T extends HTMLElement>(sel: string): T {
  const e = document.querySelector<T>(sel);
  if (e === null) throw new Error(`[scene page] scene.html lacks ${sel}`);
  return e;
}

/** The asset URLs a scene names (meshes of its environment). */
function assetUrls(doc: unknown): string[] {
  const meshes = (doc as { environment?: { meshes?: { src?: unknown }[] } }).environment?.meshes ?? [];
  return meshes.map((m) => m.src).filter((s): s is string => typeof s === 'string');
}

/** Asks with the page's own dialog (a test can click it). */
function ask(origins: string[]): Promise<boolean> {
  const dialog = el<HTMLDialogElement>('#consent');
  el('#consent-origins').textContent = origins.join(', ');
  dialog.showModal();
  return new Promise((resolve) => {
    el('#consent-yes').onclick = () => { dialog.close(); resolve(true); };
    el('#consent-no').onclick = () => { dialog.close(); resolve(false); };
  });
}

async function loadDoc(href: string): Promise<{ value: unknown; text: string }> {
  const source = sceneSourceFromLocation(href);
  const failed = (r: LinkResult): never => { throw new Error(r.ok ? '' : r.diagnostics.map((d) => d.message).join(' ')); };
  if (source.kind === 'hash') {
    const r = decodeSceneLink(source.hash);
    return r.ok ? r : failed(r);
  }
  const url = source.kind === 'url' ? source.url : new URL(DEFAULT_SCENE, href).href;
  const r = await fetchSceneText(url, { fetch: (input, init) => fetch(input, init) });
  return r.ok ? r : failed(r);
}

async function start(): Promise<AdaptWorld> {
  const status = el('#status');
  const params = new URLSearchParams(location.search);
  const { value, text } = await loadDoc(location.href);
  const consent = await confirmRemoteAssets(assetUrls(value), location.href, ask);
  if (!consent.allowed) throw new Error(`Not run: ${consent.diagnostics.map((d) => d.message).join(' ') || 'the scene names assets that were not allowed.'}`);
  const workers = params.has('workers') ? Number(params.get('workers')) : 2;
  const timeout = params.get('workerTimeout');
  const world = await createWorld({ scene: value, canvas: el<HTMLCanvasElement>('#viewer'), workers, autoplay: !isTestMode(location.search), ...(timeout !== null ? { workerTimeoutMs: Number(timeout) } : {}) });
  el('#title').textContent = world.scene.title ?? 'Scene';
  el('#description').textContent = world.scene.description ?? '';
  status.textContent = `${world.scene.characters.length} characters · ${world.modeReason}`;
  const log = el('#log');
  world.on('event', (n) => {
    const li = document.createElement('li');
    li.textContent = `${n.time.toFixed(1)} s ${n.event} ${n.status}${n.reason ? ` (${n.reason})` : ''}`;
    log.prepend(li);
    while (log.childElementCount > 8) log.lastElementChild?.remove();
  });
  el('#share').onclick = () => {
    const link = sceneLinkUrl(`${location.origin}${location.pathname}`, text);
    const out = el<HTMLInputElement>('#link');
    out.value = link;
    out.hidden = false;
    out.select();
    void navigator.clipboard?.writeText(link).catch(() => undefined);
  };
  el('#play').onclick = () => { if (world.playing) world.pause(); else world.play(); el('#play').textContent = world.playing ? 'Pause' : 'Play'; };
  el('#play').textContent = world.playing ? 'Pause' : 'Play';
  return world;
}

const started = start();
started.catch((e: unknown) => {
  const status = el('#status');
  status.classList.add('error');
  if (e instanceof SceneInvalidError) {
    status.textContent = 'This scene was refused; nothing runs:';
    const list = el('#diagnostics');
    for (const d of e.diagnostics) {
      const li = document.createElement('li');
      li.textContent = `${jsonPath(d.path)}: ${d.message} (${d.code})`;
      list.append(li);
    }
  } else {
    status.textContent = e instanceof Error ? e.message : String(e);
  }
});
if (isTestMode(location.search)) installTestHook(started);
