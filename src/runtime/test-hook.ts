/**
 * `window.__adapt`, the one Playwright hook of every page (DESIGN.md section 9): present only
 * when the page is opened with `?test`. Each page fills in the common part; some add their
 * own tools (the demo page: a slider parameter, file import). Tests step a fixed number of
 * frames, await a settled (drawn) frame and read the pose hash, so screenshots and hashes
 * come from a fixed simulated time. docs/embedding.md shows how a page that embeds the
 * runtime installs it (`installTestHook` of src/runtime/embed).
 */

/** What every page's hook has. */
export interface AdaptTestHook {
  /** Resolves once the page's world runs and its first frame is drawn (rejects with why not). */
  readonly ready: Promise<void>;
  /** Steps `n` fixed frames, draws the last, and resolves after it is on screen. */
  step(n: number): Promise<void>;
  /** Resolves after the next frame is on screen (nothing is stepped). */
  settled(): Promise<void>;
  /** The pose hash of DESIGN.md section 8 (uint32); a promise where the world runs in a worker. */
  hash(): number | Promise<number>;
  /** Simulated seconds and frames stepped so far. */
  time(): number;
  frame(): number;
  /** The embedding runtime's mode ('shared' or 'main'), on pages that embed it. */
  mode?(): string | undefined;
  /** Demo page: sets a pose graph parameter the way its slider does. */
  setParam?(name: string, value: number): void;
  /** Demo page: imports a file's bytes (base64) in the page. */
  importBytes?(base64: string, fileName: string): Promise<unknown>;
}

declare global {
  interface Window {
    /** Present only when the page was opened with `?test`. */
    __adapt?: AdaptTestHook;
  }
}

/** True when the page URL asks for the test hook (`?test`). */
export function isTestMode(search: string): boolean {
  return new URLSearchParams(search).has('test');
}

/** Resolves after the browser has presented the next frame (two animation frames). */
export function nextPaint(): Promise<void> {
  return new Promise((resolve) => {
    requestAnimationFrame(() => requestAnimationFrame(() => resolve()));
  });
}
