/**
 * The demo page (`npm start` until the editor exists): the viewer with one character posed
 * every frame by its coordinator's pose graph, and a slider per pose graph parameter.
 * With `?test` it runs no loop and exposes `window.__adapt` instead (see test-hook.ts).
 */
import { createDemoWorld } from '../../choreographers/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { createFixedStepLoop } from '../../core/world/index.ts';
import { createSkeletonView, createViewer, type SkeletonView, type Viewer } from '../../viewer/index.ts';
import { createParamPanel, paramRangesFrom, type ParamBounds, type ParamPanel, type ParamSource } from './param-panel.ts';
import { installTestHook, isTestMode } from './test-hook.ts';

/** The canvas size: small, because tests render through software GL. */
export const DEMO_CANVAS = { width: 480, height: 360 } as const;

/** One character as the page draws it: the fields of the world's characters it reads. */
export interface DemoCharacter {
  readonly id: string;
  readonly skeleton: SkeletonDef;
  /** The character's coordinator; `plan.params` (when present) gives the slider ranges. */
  readonly coordinator: ParamSource & { readonly plan?: { readonly params: ParamBounds } };
  /** Model-space joint translations of the final pose (3 per joint, metres). */
  readonly worldT: Float32Array;
  /** Model-space joint rotations of the final pose (4 per joint, x y z w). */
  readonly worldR: Float32Array;
  /** Root placement in the world: position (metres) and heading about +Y (radians). */
  readonly root: { readonly position: ArrayLike<number>; readonly heading: number };
}

/** The part of a World the page uses (src/core/world's World satisfies it). */
export interface DemoWorld {
  readonly frame: number;
  readonly time: number;
  step(nFrames?: number): void;
  poseHash(): number;
  readonly characters: readonly DemoCharacter[];
}

/** The page's parts, for {@link attachWorld}. */
interface PageState {
  viewer: Viewer;
  panelHost: HTMLElement;
  status: HTMLElement;
  world: DemoWorld | null;
  view: SkeletonView | null;
  panel: ParamPanel | null;
}

let page: PageState | null = null;

/** Draws the attached world's latest pose (or the rest pose before one is attached). */
function draw(state: PageState): void {
  const world = state.world;
  if (world !== null && state.view !== null && world.characters.length > 0) {
    const c = world.characters[0];
    state.view.update(c.worldT, c.worldR);
    const o = state.view.object;
    o.position.set(c.root.position[0], c.root.position[1], c.root.position[2]);
    o.rotation.set(0, c.root.heading, 0);
    state.viewer.frame(c.root.position[0], c.root.position[2]);
    state.panel?.refresh();
  }
  state.viewer.render();
}

/**
 * Shows `world` on the page: a skeleton view of its first character, and one slider per
 * parameter of that character's coordinator. Replaces any world shown before. The page
 * must have been started (the module does that on load).
 */
export function attachWorld(world: DemoWorld): void {
  if (page === null) throw new Error('[demo] attachWorld called before the page started');
  const state = page;
  state.view?.dispose();
  state.panel?.dispose();
  state.world = world;
  const c = world.characters[0];
  if (c === undefined) throw new Error('[demo] the world has no characters to show');
  state.view = createSkeletonView(c.skeleton);
  state.viewer.scene.add(state.view.object);
  const bounds = c.coordinator.plan?.params;
  state.panel = createParamPanel(state.panelHost, c.coordinator, bounds ? { rangeOf: paramRangesFrom(bounds) } : {});
  state.status.textContent = `${c.id}: ${c.skeleton.jointNames.length} joints`;
  draw(state);
}

/** Runs the world at 60 Hz simulated from the page's clock, drawing every display frame. */
function runLoop(state: PageState): void {
  const loop = createFixedStepLoop({ rate: 60, maxStepsPerTick: 4 });
  const tick = (nowMs: number): void => {
    const n = loop.tick(nowMs / 1000);
    if (state.world !== null && n > 0) state.world.step(n);
    loop.advance(n);
    draw(state);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

/** The seed from `?seed=<n>` (an integer), else 1. */
function seedFrom(search: string): number {
  const seed = Number(new URLSearchParams(search).get('seed') ?? '1');
  return Number.isInteger(seed) ? seed : 1;
}

/** Starts the page on `doc`: viewer, panel and either the animation loop or the test hook. */
function startPage(doc: Document): void {
  const canvas = doc.querySelector<HTMLCanvasElement>('#viewer');
  const panelHost = doc.querySelector<HTMLElement>('#params');
  const status = doc.querySelector<HTMLElement>('#status');
  if (!canvas || !panelHost || !status) throw new Error('[demo] demo.html lacks #viewer, #params or #status');
  const viewer = createViewer(canvas, DEMO_CANVAS);
  const state: PageState = { viewer, panelHost, status, world: null, view: null, panel: null };
  page = state;
  const testing = isTestMode(doc.location.search);
  let resolveReady: () => void = () => {};
  let rejectReady: (error: unknown) => void = () => {};
  const ready = new Promise<void>((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
  if (testing) {
    installTestHook({
      step: (n) => state.world?.step(n),
      draw: () => draw(state),
      hash: () => state.world?.poseHash() ?? 0,
      time: () => state.world?.time ?? 0,
      frame: () => state.world?.frame ?? 0,
      setParam: (name, value) => {
        if (state.panel === null) throw new Error('[demo] no world attached');
        state.panel.set(name, value);
      },
    }, ready);
  }
  try {
    attachWorld(createDemoWorld(seedFrom(doc.location.search)));
  } catch (error: unknown) {
    // Tests awaiting `__adapt.ready` fail at once rather than time out.
    if (testing) rejectReady(error);
    throw error;
  }
  if (!testing) runLoop(state);
  resolveReady();
}

try {
  startPage(document);
} catch (error: unknown) {
  const message = error instanceof Error ? error.message : String(error);
  const status = document.querySelector('#status');
  if (status) status.textContent = `Failed to start: ${message}`;
  throw error;
}
