/**
 * `npm run bench -- navmesh [--json]`: navmesh build times with recast-navigation-js for the
 * RecastDemo levels (../shared/fixtures/navmesh, skipped when absent) and the crowd bench's
 * plaza, in each build mode, median of 3 builds. Agent: radius 0.4 m, height 2 m, climb 0.9 m.
 */
import { existsSync, readFileSync } from 'node:fs';
import { NavEnvironmentSchema, collectWalkableGeometry, readObj, type NavBuildInput, type NavEnvironmentDef, type NavTriangles } from '../src/core/nav/index.ts';
import { createRecastNavigator, initRecast } from '../src/nav-recast/index.ts';
import { plazaEnvironment } from './crowd.ts';

interface Row { level: string; mode: string; cellSize: number; buildMs: number; polys: number; tiles: number; ok: boolean }

function buildInput(env: NavEnvironmentDef, triangles: NavTriangles): NavBuildInput {
  return { triangles, ground: env.ground, boxes: env.boxes, offMeshLinks: [], params: env.build, crowd: env.crowd, maxAgents: 16, maxAgentRadius: 0.5 };
}

function measure(level: string, triangles: NavTriangles, extra: Record<string, unknown>, modes: readonly string[], sizes: readonly number[]): Row[] {
  const rows: Row[] = [];
  for (const mode of modes) {
    for (const cellSize of sizes) {
      const env = NavEnvironmentSchema.parse({ ...extra, build: { mode, cellSize, cellHeight: 0.2, agentRadius: 0.4, agentHeight: 2, agentMaxClimb: 0.9 } });
      const times: number[] = [];
      let polys = 0, tiles = 0, ok = true;
      for (let k = 0; k < 3; k++) {
        const nav = createRecastNavigator();
        const t0 = performance.now();
        const r = nav.build(buildInput(env, triangles));
        times.push(performance.now() - t0);
        if (r.ok) { polys = r.stats.polys; tiles = r.stats.tiles; } else ok = false;
        nav.destroy();
      }
      times.sort((a, b) => a - b);
      rows.push({ level, mode, cellSize, buildMs: Math.round(times[1] * 10) / 10, polys, tiles, ok });
    }
  }
  return rows;
}

/** Runs the bench. */
export async function run(args: string[]): Promise<void> {
  const json = args.includes('--json');
  await initRecast();
  const rows: Row[] = [];
  const modes = ['solo', 'tiled', 'tilecache'] as const;
  for (const file of ['nav_test.obj', 'dungeon.obj']) {
    const path = `../shared/fixtures/navmesh/${file}`;
    if (!existsSync(path)) { console.error(`[navmesh] skipped ${file}: ${path} is absent`); continue; }
    const obj = readObj(readFileSync(path, 'utf8'));
    if (!obj.ok) throw new Error(`[navmesh] ${file}: ${obj.message}`);
    rows.push(...measure(file, obj.mesh, {}, modes, [0.1, 0.2, 0.3]));
  }
  const plaza = plazaEnvironment(2000);
  rows.push(...measure('plaza (crowd bench)', collectWalkableGeometry(plaza).triangles, { ground: plaza.ground, boxes: plaza.boxes }, modes, [0.2, 0.3]));
  console.log('level                 mode       cell m  build ms   polys  tiles');
  for (const r of rows) console.log(`${r.level.padEnd(21)} ${r.mode.padEnd(10)} ${r.cellSize.toFixed(1).padStart(6)}  ${(r.ok ? r.buildMs.toFixed(1) : 'failed').padStart(8)}  ${String(r.polys).padStart(6)}  ${String(r.tiles).padStart(5)}`);
  if (json) console.log(JSON.stringify({ bench: 'navmesh', rows }));
}
