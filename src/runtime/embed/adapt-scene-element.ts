/**
 * `<adapt-scene src="scene.json" autoplay workers="2" width="480" height="360">`: a custom
 * element for pages with no build step. It fetches the scene (the same capped, http(s)-only
 * fetch as `?scene=` links), draws it on a canvas of its own and runs it with createWorld;
 * removing the element disposes the world. `element.world` is a promise for the world;
 * the element dispatches `adapt-ready` (detail: the world) or `adapt-error` (detail: the
 * message), and shows the message in itself when the scene is refused.
 */
import { fetchSceneText } from '../links/index.ts';
import { createWorld, type AdaptWorld } from './runtime.ts';

/** The element's class (registered as `adapt-scene` by defineAdaptScene). */
export class AdaptSceneElement extends HTMLElement {
  /** The world, once the element is connected (rejects with why it could not start). */
  world: Promise<AdaptWorld> | undefined;
  private running: AdaptWorld | undefined;
  private gone = false;

  connectedCallback(): void {
    if (this.world !== undefined) return;
    this.gone = false;
    const canvas = document.createElement('canvas');
    canvas.width = Number(this.getAttribute('width') ?? 480);
    canvas.height = Number(this.getAttribute('height') ?? 360);
    canvas.style.display = 'block';
    this.replaceChildren(canvas);
    const src = this.getAttribute('src');
    this.world = (async () => {
      if (src === null) throw new Error('<adapt-scene> needs a src attribute');
      const r = await fetchSceneText(new URL(src, document.baseURI).href, { fetch: (input, init) => fetch(input, init) });
      if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join(' '));
      const workers = this.hasAttribute('workers') ? Number(this.getAttribute('workers')) : undefined;
      const w = await createWorld({ scene: r.value, canvas, autoplay: this.hasAttribute('autoplay'), ...(workers !== undefined ? { workers } : {}) });
      if (this.gone) { w.dispose(); throw new Error('<adapt-scene> was removed before its scene started'); }
      this.running = w;
      return w;
    })();
    this.world.then(
      (w) => this.dispatchEvent(new CustomEvent('adapt-ready', { detail: w })),
      (e: unknown) => {
        const message = e instanceof Error ? e.message : String(e);
        const p = document.createElement('p');
        p.textContent = message;
        p.setAttribute('role', 'alert');
        this.append(p);
        this.dispatchEvent(new CustomEvent('adapt-error', { detail: message }));
      },
    );
  }

  disconnectedCallback(): void {
    this.gone = true;
    this.running?.dispose();
    this.running = undefined;
    this.world = undefined;
  }
}

/** Registers `<adapt-scene>` (once). */
export function defineAdaptScene(): void {
  if (typeof customElements !== 'undefined' && customElements.get('adapt-scene') === undefined) customElements.define('adapt-scene', AdaptSceneElement);
}
