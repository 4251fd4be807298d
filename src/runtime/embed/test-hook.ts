/**
 * The Playwright hook (DESIGN.md section 9): with `?test` in the page's URL, `window.__adapt`
 * lets a test step a fixed number of frames, wait for a drawn frame and read the pose hash,
 * so screenshots and hashes come from a fixed simulated time, never a running loop. Pages
 * that embed the runtime get it with `installTestHook(createWorld(...))` (docs/embedding.md).
 * The hook's type is src/runtime/test-hook.ts, shared with every page.
 */
import type { AdaptTestHook } from '../test-hook.ts';
import type { AdaptWorld } from './runtime.ts';

/** The hook over an embedded world: the common part plus `world()`. */
export interface EmbeddedTestHook extends AdaptTestHook {
  /** The world, once ready. */
  world(): AdaptWorld | undefined;
}

/** Installs `window.__adapt` over a world being created (call it when isTestMode(location.search)). */
export function installTestHook(world: Promise<AdaptWorld>): EmbeddedTestHook {
  let w: AdaptWorld | undefined;
  const need = (): AdaptWorld => { if (w === undefined) throw new Error('[adapt] the world is not ready; await window.__adapt.ready'); return w; };
  const hook: EmbeddedTestHook = {
    ready: world.then(async (x) => { w = x; await x.settled(); }),
    world: () => w,
    step: (n) => need().step(n),
    settled: () => need().settled(),
    hash: () => need().poseHash(),
    time: () => w?.time ?? 0,
    frame: () => w?.frame ?? 0,
    mode: () => w?.mode,
  };
  window.__adapt = hook;
  return hook;
}
