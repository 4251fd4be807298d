/**
 * Building a navmesh off the main thread: the messages between a page and the navmesh worker,
 * the worker's handler, and the client a page uses. The worker builds with recast, reports
 * progress (tile by tile for tiled builds), and sends back the built navmesh as the stored
 * format (transferred, not copied); the page then opens it with `stored` (or puts it in the
 * scene as base64), which takes milliseconds. The handler and the client are plain functions
 * over a port, so Node tests run them without a real thread.
 */
import { Raw } from '@recast-navigation/core';
import type { Diagnostic } from '../core/diagnostics/index.ts';
import type { NavBuildInput, NavBuildStats } from '../core/nav/index.ts';
import { buildRecastNavMesh, packStoredNavMesh } from './recast-build.ts';
import { initRecast } from './recast-navigator.ts';

/** What the page sends: a build input without callbacks or a stored navmesh. */
export type NavWorkerBuildInput = Omit<NavBuildInput, 'onProgress' | 'stored'>;

/** Page to worker. */
export interface NavWorkerRequest {
  readonly type: 'build';
  readonly id: number;
  readonly input: NavWorkerBuildInput;
}

/** Worker to page. */
export type NavWorkerResponse =
  | { readonly type: 'progress'; readonly id: number; readonly fraction: number; readonly stage: string }
  | { readonly type: 'done'; readonly id: number; readonly ok: true; readonly stored: Uint8Array; readonly stats: NavBuildStats; readonly diagnostics: readonly Diagnostic[] }
  | { readonly type: 'done'; readonly id: number; readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** The result of a build in the worker. */
export type NavWorkerBuildResult =
  | { readonly ok: true; readonly stored: Uint8Array; readonly stats: NavBuildStats; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** The side of a message channel each end sees (a Worker, the worker's global scope, or a test double). */
export interface NavWorkerPort {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  onmessage: ((event: { readonly data: unknown }) => void) | null;
  terminate?(): void;
}

/** The worker's handler: builds, posts progress and the result, frees everything it built. */
export async function handleNavWorkerRequest(req: NavWorkerRequest, post: (msg: NavWorkerResponse, transfer?: Transferable[]) => void): Promise<void> {
  await initRecast();
  const outcome = buildRecastNavMesh({ ...req.input, onProgress: (fraction, stage) => post({ type: 'progress', id: req.id, fraction, stage }) });
  if (!outcome.ok) {
    post({ type: 'done', id: req.id, ok: false, diagnostics: outcome.diagnostics });
    return;
  }
  const b = outcome.built;
  const stored = packStoredNavMesh(b.navMesh, b.tileCache);
  b.tileCache?.destroy();
  if (b.meshProcess) Raw.destroy(b.meshProcess.raw);
  b.navMesh.destroy();
  const stats: NavBuildStats = { buildMs: b.buildMs, tiles: b.tiles, polys: b.polys, fromStored: false };
  post({ type: 'done', id: req.id, ok: true, stored, stats, diagnostics: b.diagnostics }, [stored.buffer as ArrayBuffer]);
}

/** Wires the handler to a worker's global scope (the worker entry calls this). */
export function serveNavWorker(scope: NavWorkerPort): void {
  scope.onmessage = (event) => {
    const req = event.data as NavWorkerRequest;
    if (req?.type !== 'build') return;
    void handleNavWorkerRequest(req, (msg, transfer) => scope.postMessage(msg, transfer));
  };
}

/** The page's side: one build at a time per request id; dispose() ends the worker. */
export interface NavWorkerClient {
  /** Builds in the worker; onProgress gets the fraction done and the stage. */
  build(input: NavWorkerBuildInput, onProgress?: (fraction: number, stage: string) => void): Promise<NavWorkerBuildResult>;
  dispose(): void;
}

/**
 * Makes a client over a port. In a page: `createNavWorkerClient(new Worker(new URL(
 * './navmesh-worker.ts', import.meta.url), { type: 'module' }))`.
 */
export function createNavWorkerClient(port: NavWorkerPort): NavWorkerClient {
  let nextId = 1;
  const pending = new Map<number, { resolve: (r: NavWorkerBuildResult) => void; onProgress?: (f: number, s: string) => void }>();
  port.onmessage = (event) => {
    const msg = event.data as NavWorkerResponse;
    const p = pending.get(msg.id);
    if (!p) return;
    if (msg.type === 'progress') { p.onProgress?.(msg.fraction, msg.stage); return; }
    pending.delete(msg.id);
    p.resolve(msg.ok ? { ok: true, stored: msg.stored, stats: msg.stats, diagnostics: msg.diagnostics } : { ok: false, diagnostics: msg.diagnostics });
  };
  return {
    build(input, onProgress) {
      const id = nextId++;
      return new Promise((resolve) => {
        pending.set(id, { resolve, onProgress });
        const req: NavWorkerRequest = { type: 'build', id, input };
        port.postMessage(req);
      });
    },
    dispose() {
      port.onmessage = null;
      port.terminate?.();
      pending.clear();
    },
  };
}
