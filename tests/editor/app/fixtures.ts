/**
 * Fixtures for the app shell's tests: the standard environment (loaded once per file: Rapier
 * and Recast WebAssembly), the example scenes as the editor holds them, a frame scheduler
 * whose clock and frames the test drives, and a fake fetch over public/.
 */
import { readFileSync } from 'node:fs';
import { loadStandardEnv, validateSceneDocument, type SceneDocument, type StandardEnv } from '../../../src/runtime/scene/index.ts';
import type { FrameScheduler } from '../../../src/editor/app/scene-runner.ts';

let envPromise: Promise<StandardEnv> | undefined;

/** The standard environment, loaded once. */
export function standardEnv(): Promise<StandardEnv> {
  envPromise ??= loadStandardEnv();
  return envPromise;
}

/** The text of public/assets/scenes/<name>.json. */
export function exampleText(name: string): string {
  return readFileSync(`public/assets/scenes/${name}.json`, 'utf8');
}

/** An example scene, validated (defaults filled in). */
export function exampleDoc(env: StandardEnv, name: string): SceneDocument {
  const v = validateSceneDocument(JSON.parse(exampleText(name)), env.validation);
  if (!v.ok) throw new Error(`${name} does not validate`);
  return v.scene;
}

/** The conversation scene without its time trigger, so nothing starts by itself. */
export function quietConversation(env: StandardEnv): SceneDocument {
  return { ...exampleDoc(env, 'conversation'), triggers: [] };
}

/** A scheduler the test drives: `advance(ms)` moves the clock and runs the frame requested. */
export interface ManualFrames extends FrameScheduler {
  advance(ms: number): void;
  readonly pending: number;
}

export function manualFrames(): ManualFrames {
  let now = 0;
  let queue: (() => void)[] = [];
  return {
    now: () => now,
    request(cb) { queue.push(cb); return queue.length; },
    cancel() { queue = []; },
    advance(ms) {
      now += ms;
      const run = queue;
      queue = [];
      for (const cb of run) cb();
    },
    get pending() { return queue.length; },
  };
}

/** A fetch that serves files of public/ for URLs under http://editor.test/. */
export const publicFetch: typeof fetch = async (input) => {
  const url = new URL(typeof input === 'string' ? input : input instanceof URL ? input.href : input.url);
  if (url.origin !== 'http://editor.test') return new Response('no', { status: 404 });
  try {
    return new Response(readFileSync(`public${decodeURIComponent(url.pathname)}`));
  } catch {
    return new Response('not found', { status: 404 });
  }
};

/** The page the tests pretend to be. */
export const PAGE_URL = 'http://editor.test/index.html';
