/**
 * The page's test hook (DESIGN.md section 9): with `?test` in the URL the page runs no
 * animation loop and exposes `window.__adapt`, so browser tests render fixed simulated times.
 */
import { nextPaint, type AdaptTestHook } from '../test-hook.ts';

/** What {@link AdaptTestHook.importBytes} reports of one import (the fields a Node import is compared on). */
export interface ImportSummary {
  readonly ok: boolean;
  /** Joints of the imported skeleton (0 when the import failed). */
  readonly joints: number;
  /** Standing height, metres (NaN when the import failed). */
  readonly heightM: number;
  /** Clip names, in the import's order. */
  readonly clips: string[];
  /** Humanoid bones the mapping found. */
  readonly mapped: number;
}

/**
 * Imports a file's bytes (base64) with the same `importFile` Node runs, and summarizes the
 * result: the browser half of the check that import runs unchanged in both. The importers
 * load on the first call (their own chunk), so the page itself does not carry them.
 */
export async function importBytes(base64: string, fileName: string): Promise<ImportSummary> {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  const { importFile } = await import('../../assets/index.ts');
  const r = await importFile(bytes, fileName);
  if (!r.ok) return { ok: false, joints: 0, heightM: NaN, clips: [], mapped: 0 };
  return {
    ok: true,
    joints: r.skeleton.jointNames.length,
    heightM: r.report.heightM,
    clips: r.clips.map((c) => c.name),
    mapped: Object.keys(r.mapping.bones).length,
  };
}

/** What the hook drives; the demo page supplies it. */
export interface TestHookTarget {
  step(n: number): void;
  draw(): void;
  hash(): number;
  time(): number;
  frame(): number;
  setParam(name: string, value: number): void;
}

/**
 * Installs `window.__adapt` over `target`. `ready` is the page's own readiness promise.
 * Returns a function that removes the hook.
 */
export { isTestMode } from '../test-hook.ts';

export function installTestHook(target: TestHookTarget, ready: Promise<void>): () => void {
  const hook: AdaptTestHook = {
    ready,
    async step(n: number): Promise<void> {
      if (!Number.isInteger(n) || n < 0) throw new Error(`[demo] __adapt.step needs a whole number >= 0, got ${n}`);
      await ready;
      target.step(n);
      target.draw();
      await nextPaint();
    },
    async settled(): Promise<void> { await ready; target.draw(); await nextPaint(); },
    hash: () => target.hash(),
    time: () => target.time(),
    frame: () => target.frame(),
    setParam: (name: string, value: number) => target.setParam(name, value),
    importBytes,
  };
  window.__adapt = hook;
  return () => {
    if (window.__adapt === hook) window.__adapt = undefined;
  };
}
