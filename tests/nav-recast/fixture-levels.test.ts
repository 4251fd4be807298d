import { existsSync, readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import { NavEnvironmentSchema, readObj, type Navigator } from '../../src/core/nav/index.ts';
import { createRng, type Rng } from '../../src/core/world/index.ts';
import { createRecastNavigator, initRecast } from '../../src/nav-recast/index.ts';

const DIR = '../shared/fixtures/navmesh';
const present = existsSync(`${DIR}/nav_test.obj`) && existsSync(`${DIR}/dungeon.obj`);
if (!present) console.warn(`[fixture-levels] skipped: ${DIR} (the shared RecastDemo levels) is absent`);

beforeAll(async () => { await initRecast(); });

/** A seeded random point on the navmesh, chosen by triangle area. */
function randomPoints(nav: Navigator, rng: Rng, n: number): number[][] {
  const { positions: p, indices: t } = nav.debugMesh();
  const cum: number[] = [];
  let total = 0;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i], t[i + 1], t[i + 2]].map((k) => [p[3 * k], p[3 * k + 1], p[3 * k + 2]]);
    const ux = b[0] - a[0], uz = b[2] - a[2], vx = c[0] - a[0], vz = c[2] - a[2];
    total += Math.abs(ux * vz - uz * vx) / 2;
    cum.push(total);
  }
  const out: number[][] = [];
  for (let k = 0; k < n; k++) {
    const x = rng.next() * total;
    let lo = 0;
    while (cum[lo] < x) lo++;
    const [a, b, c] = [t[3 * lo], t[3 * lo + 1], t[3 * lo + 2]].map((q) => [p[3 * q], p[3 * q + 1], p[3 * q + 2]]);
    let r1 = rng.next(), r2 = rng.next();
    if (r1 + r2 > 1) { r1 = 1 - r1; r2 = 1 - r2; }
    out.push([0, 1, 2].map((d) => a[d] + r1 * (b[d] - a[d]) + r2 * (c[d] - a[d])));
  }
  return out;
}

describe.runIf(present)('the RecastDemo levels', () => {
  for (const file of ['nav_test.obj', 'dungeon.obj']) {
    test(`${file}: the navmesh builds and 20 seeded random path queries between points 10 m apart succeed`, () => {
      const obj = readObj(readFileSync(`${DIR}/${file}`, 'utf8'));
      expect(obj.ok).toBe(true);
      if (!obj.ok) return;
      const env = NavEnvironmentSchema.parse({ build: { mode: 'tiled', cellSize: 0.2, cellHeight: 0.2, agentRadius: 0.4, agentHeight: 2, agentMaxClimb: 0.9 } });
      const nav = createRecastNavigator();
      const built = nav.build({ triangles: obj.mesh, boxes: [], offMeshLinks: [], params: env.build, crowd: env.crowd, maxAgents: 4, maxAgentRadius: 0.5 });
      expect(built.ok).toBe(true);
      if (!built.ok) return;
      expect(built.stats.polys).toBeGreaterThan(100);
      const rng = createRng(20240605);
      // Islands (ledges, rooftops) exist in both levels: keep the points on the largest part
      // reachable from one of the first five, then query pairs among them.
      const pts = randomPoints(nav, rng, 400);
      const out = new Float64Array(3 * 512);
      const reachable = (from: number[]) => pts.filter((q) => { const r = nav.findPath(from, q, out); return r.ok && !r.partial; });
      const main = pts.slice(0, 5).map(reachable).reduce((best, s) => (s.length > best.length ? s : best));
      expect(main.length).toBeGreaterThan(100);
      let done = 0;
      for (let k = 0; done < 20 && k < 2000; k++) {
        const a = main[rng.int(0, main.length)], b = main[rng.int(0, main.length)];
        if (Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 10) continue;
        const r = nav.findPath(a, b, out);
        expect(r.ok).toBe(true);
        expect(r.partial).toBe(false);
        expect(r.length).toBeGreaterThanOrEqual(Math.hypot(a[0] - b[0], a[2] - b[2]) - 0.5);
        const e = 3 * (r.nCorners - 1);
        expect(Math.hypot(out[e] - b[0], out[e + 2] - b[2])).toBeLessThan(0.5);
        done++;
      }
      expect(done).toBe(20);
      nav.destroy();
    });
  }
});
