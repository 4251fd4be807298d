import { beforeAll, expect, test } from 'vitest';
import { NavEnvironmentSchema, collectWalkableGeometry, createSceneNavigation, encodeBase64, type NavEnvironmentDef } from '../../src/core/nav/index.ts';
import { createNavWorkerClient, initRecast, recastLiveObjects, recastNavigatorFactory, serveNavWorker, type NavWorkerBuildInput, type NavWorkerPort } from '../../src/nav-recast/index.ts';

beforeAll(async () => { await initRecast(); });

/** Two ports joined in this thread, delivering asynchronously and by structured clone, as a worker would. */
function portPair(): [NavWorkerPort, NavWorkerPort] {
  const a: NavWorkerPort = { onmessage: null, postMessage: (m) => { const d = structuredClone(m); setTimeout(() => b.onmessage?.({ data: d }), 0); } };
  const b: NavWorkerPort = { onmessage: null, postMessage: (m) => { const d = structuredClone(m); setTimeout(() => a.onmessage?.({ data: d }), 0); } };
  return [a, b];
}

const input = (env: NavEnvironmentDef): NavWorkerBuildInput => ({
  triangles: collectWalkableGeometry(env).triangles, ground: env.ground, boxes: env.boxes, offMeshLinks: env.offMeshLinks,
  params: env.build, crowd: env.crowd, maxAgents: 8, maxAgentRadius: 0.5,
});

test('the navmesh worker builds with progress and sends back a navmesh that opens at once', async () => {
  const [page, worker] = portPair();
  serveNavWorker(worker);
  const client = createNavWorkerClient(page);
  const env = NavEnvironmentSchema.parse({ ground: { min: [-20, -12], max: [20, 12] }, boxes: [{ center: [0, 1, 0], size: [2, 2, 10] }], build: { mode: 'tiled', tileSizeVoxels: 32 } });
  const progress: number[] = [];
  const r = await client.build(input(env), (f) => progress.push(f));
  expect(r.ok).toBe(true);
  if (!r.ok) return;
  expect(progress.length).toBeGreaterThan(10);
  expect(progress[progress.length - 1]).toBe(1);
  const opened = createSceneNavigation({ ...env, navmesh: encodeBase64(r.stored) }, [], { navigators: { recast: recastNavigatorFactory } });
  expect(opened.buildStats?.fromStored).toBe(true);
  const out = new Float64Array(3 * 32);
  const p = opened.navigator!.findPath([-15, 0, 0], [15, 0, 0], out);
  expect(p.ok && !p.partial && p.nCorners > 2).toBe(true);
  opened.dispose();

  const failed = await client.build(input(NavEnvironmentSchema.parse({})));
  expect(failed.ok).toBe(false);
  if (!failed.ok) expect(failed.diagnostics[0].code).toBe('nav/empty-level');
  client.dispose();
  expect(recastLiveObjects()).toBe(0);
});
