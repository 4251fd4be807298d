/**
 * A minimal React page that embeds the runtime: a <Scene> component creates the world on its
 * canvas when it mounts and disposes it when it unmounts. `?test` installs window.__adapt,
 * `?scene=plaza` picks another example scene and `?workers=0` runs it in one thread;
 * the "Remove" button unmounts the scene (the e2e test checks that everything is freed).
 */
import { StrictMode, useEffect, useRef, useState } from 'react';
import { createRoot } from 'react-dom/client';
import { createWorld, installTestHook, isTestMode, type AdaptWorld } from 'adapt-web';

const testing = isTestMode(location.search);
const params = new URLSearchParams(location.search);
/** `?scene=<name>` picks another example scene, `?workers=K` the pose workers (0: one thread). */
const sceneName = params.get('scene') ?? 'conversation';
const workers = params.has('workers') ? Number(params.get('workers')) : undefined;

function Scene({ url, onWorld }: { url: string; onWorld: (w: AdaptWorld | null) => void }) {
  const canvas = useRef<HTMLCanvasElement>(null);
  const [status, setStatus] = useState('loading...');
  useEffect(() => {
    let world: AdaptWorld | undefined;
    let cancelled = false;
    const created = fetch(url).then((r) => r.json()).then((scene: unknown) => createWorld({ scene, canvas: canvas.current ?? undefined, autoplay: !testing, ...(workers !== undefined ? { workers } : {}) }));
    if (testing) installTestHook(created);
    created.then((w) => {
      if (cancelled) { w.dispose(); return; }
      world = w;
      onWorld(w);
      setStatus(w.modeReason);
    }, (e: unknown) => setStatus(String(e)));
    return () => { cancelled = true; world?.dispose(); onWorld(null); };
  }, [url, onWorld]);
  return (
    <figure>
      <canvas ref={canvas} width={480} height={360} />
      <figcaption id="status">{status}</figcaption>
    </figure>
  );
}

function App() {
  const [shown, setShown] = useState(true);
  const last = useRef<AdaptWorld | null>(null);
  (window as { __example?: unknown }).__example = { world: () => last.current };
  return (
    <main>
      <h1>Conversation</h1>
      <button onClick={() => setShown(false)}>Remove</button>
      {shown && <Scene url={`../../../public/assets/scenes/${sceneName}.json`} onWorld={(w) => { if (w) last.current = w; }} />}
    </main>
  );
}

const root = document.getElementById('root');
if (root) createRoot(root).render(<StrictMode><App /></StrictMode>);
