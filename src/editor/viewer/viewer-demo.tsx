/**
 * The viewer's demo page (viewer-demo.html, served by the Vite dev server at
 * /src/editor/viewer/viewer-demo.html): `<Viewport>` over a running scene, with a side panel
 * that shows the selection, the last move and, for a selected character, the contributions
 * table. `?scene=demo|conversation|plaza|theatre` picks the scene (default: the viewer demo
 * scene of demo-scene.ts), `?overlays=shadows,paths` the overlays, `?select=ann` a first
 * selection. With `?test` it does not play and installs `window.__adapt` (step, settled,
 * hash, time, frame) and `window.__viewer` (the viewport), so screenshots come from a fixed
 * simulated time.
 */
import { useEffect, useState } from 'react';
import { createRoot } from 'react-dom/client';
import { createFixedStepLoop } from '../../core/world/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, type SceneDocument, type SceneSimulation } from '../../runtime/scene/index.ts';
import { isTestMode, type AdaptTestHook } from '../../runtime/test-hook.ts';
import { choreographerCssColor } from './choreographer-colors.ts';
import { viewerDemoScene } from './demo-scene.ts';
import type { EditorViewport } from './editor-viewport.ts';
import { OVERLAY_NAMES, type OverlayName, type OverlayState } from './overlay.ts';
import type { PickTarget } from './pick-proxies.ts';
import { Viewport } from './viewport.tsx';

declare global {
  interface Window {
    /** The demo page's viewport, with `?test`. */
    __viewer?: { viewport(): EditorViewport | null };
  }
}

const params = new URLSearchParams(location.search);
const testing = isTestMode(location.search);

async function loadScene(): Promise<{ doc: SceneDocument; sim: SceneSimulation }> {
  const name = params.get('scene') ?? 'demo';
  const file = name === 'demo' ? 'conversation' : name;
  const json = await (await fetch(`/assets/scenes/${file}.json`)).json() as Record<string, unknown>;
  const env = await loadStandardEnv();
  const v = validateSceneDocument(name === 'demo' ? viewerDemoScene(json) : json, env.validation);
  if (!v.ok) throw new Error(v.diagnostics.map((d) => d.message).join('; '));
  return { doc: v.scene, sim: createSceneSimulation(v.scene, v.library, env.simulation) };
}

const nextFrame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
const drawn = async (): Promise<void> => { await nextFrame(); await nextFrame(); };

function Demo({ doc, sim }: { doc: SceneDocument; sim: SceneSimulation }) {
  const initial = new Set((params.get('overlays') ?? '').split(',').filter(Boolean));
  const [overlays, setOverlays] = useState<Partial<OverlayState>>(() =>
    Object.fromEntries(OVERLAY_NAMES.filter((n) => initial.has(n)).map((n) => [n, true])));
  const first = params.get('select');
  const [selection, setSelection] = useState<PickTarget | null>(first === null ? null : { kind: 'character', id: first });
  const [moved, setMoved] = useState('');
  const [viewport, setViewport] = useState<EditorViewport | null>(null);
  const [tick, setTick] = useState(0);
  useEffect(() => {
    if (testing) return;
    const loop = createFixedStepLoop({ rate: 60, maxStepsPerTick: 4 });
    let raf = 0;
    const step = (): void => {
      const n = loop.tick(performance.now() / 1000);
      sim.step(n);
      loop.advance(n);
      raf = requestAnimationFrame(step);
    };
    raf = requestAnimationFrame(step);
    const table = setInterval(() => setTick((t) => t + 1), 500);
    return () => { cancelAnimationFrame(raf); clearInterval(table); };
  }, [sim]);
  useEffect(() => { window.__viewer = { viewport: () => viewport }; }, [viewport]);
  const rows = selection?.kind === 'character' ? viewport?.contributions(selection.id) ?? [] : [];
  return (
    <div style={{ display: 'flex', gap: 12, padding: 8 }} data-tick={tick}>
      <div style={{ width: 640, height: 420 }}>
        <Viewport sim={sim} doc={doc} overlays={overlays} selection={selection} onViewport={setViewport}
          onOverlayChange={(name: OverlayName, on: boolean) => setOverlays((o) => ({ ...o, [name]: on }))}
          onSelect={setSelection} onMove={(kind, id, p) => setMoved(`${kind} ${id} to [${p.map((x) => x.toFixed(2)).join(', ')}]`)} />
      </div>
      <aside style={{ width: 300, fontSize: 12 }}>
        <h1 style={{ fontSize: 14, margin: '0 0 4px' }}>{doc.title ?? 'Scene'}</h1>
        <p data-testid="demo-selection">Selected: {selection === null ? 'nothing' : `${selection.kind} ${selection.id}`}</p>
        <p data-testid="demo-moved">{moved === '' ? 'Drag the selected thing to move it.' : `Moved ${moved}`}</p>
        <button type="button" onClick={() => setMoved(`camera: ${JSON.stringify(viewport?.cameraView())}`)}>Camera view</button>
        {rows.length > 0 && (
          <table data-testid="demo-contributions" style={{ borderCollapse: 'collapse', marginTop: 8 }}>
            <tbody>
              {rows.filter((r) => Object.keys(r.effective).length > 0).map((r) => (
                <tr key={r.joint}>
                  <td style={{ paddingRight: 6 }}>{r.joint}</td>
                  <td>{Object.entries(r.effective).map(([id, s]) => (
                    <span key={id} style={{ color: choreographerCssColor(id), marginRight: 6 }}>{id} {(100 * s).toFixed(0)}%</span>
                  ))}</td>
                </tr>
              ))}
            </tbody>
          </table>
        )}
      </aside>
    </div>
  );
}

const started = loadScene();
if (testing) {
  let sim: SceneSimulation | undefined;
  const need = (): SceneSimulation => { if (sim === undefined) throw new Error('[viewer demo] not ready: await window.__adapt.ready'); return sim; };
  const hook: AdaptTestHook = {
    ready: started.then(async (s) => {
      sim = s.sim;
      while (window.__viewer?.viewport() == null) await nextFrame(); // mounted, viewport made
      await drawn();
    }),
    step: async (n) => { need().step(n); await drawn(); },
    settled: drawn,
    hash: () => need().poseHash(),
    time: () => sim?.time ?? 0,
    frame: () => sim?.frame ?? 0,
  };
  window.__adapt = hook;
}
started.then(({ doc, sim }) => {
  const root = document.getElementById('root');
  if (root === null) throw new Error('[viewer demo] viewer-demo.html lacks #root');
  createRoot(root).render(<Demo doc={doc} sim={sim} />);
}).catch((e: unknown) => { document.body.textContent = e instanceof Error ? e.message : String(e); });
