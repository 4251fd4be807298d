/**
 * A tiled navmesh build that reports progress tile by tile: the loop of recast-navigation's
 * generateTiledNavMesh (same config, same tiles, same navmesh), with a callback after each
 * tile and the native scratch (chunky mesh, vertex and index arrays, build context) freed at
 * the end. The navmesh worker uses it so a page can show how far a large build has got.
 */
import {
  Detour, NavMesh, NavMeshParams, Raw, RecastBuildContext, RecastChunkyTriMesh, TrianglesArray, VerticesArray, statusFailed,
  type OffMeshConnectionParams,
} from '@recast-navigation/core';
import { buildTiledNavMeshRcConfig, generateTileNavMeshData, tiledNavMeshGeneratorConfigDefaults, type TiledNavMeshGeneratorConfig } from '@recast-navigation/generators';

/** The result: a navmesh the caller owns, or the reason there is none. */
export type TiledBuildResult = { readonly success: true; readonly navMesh: NavMesh } | { readonly success: false; readonly error: string };

/**
 * Builds a tiled navmesh; calls onTile(done, total) after each tile. Allocates: yes (build
 * time). Bounds are the triangles' own.
 */
export function generateTiledWithProgress(
  positions: ArrayLike<number>, indices: ArrayLike<number>, config: Partial<TiledNavMeshGeneratorConfig> & { offMeshConnections?: OffMeshConnectionParams[] },
  bounds: [[number, number, number], [number, number, number]], onTile: (done: number, total: number) => void,
): TiledBuildResult {
  const cfg = { ...tiledNavMeshGeneratorConfigDefaults, ...config };
  const verts = new VerticesArray();
  verts.copy(Array.from(positions));
  const tris = new TrianglesArray();
  tris.copy(Array.from(indices));
  const context = new RecastBuildContext();
  const chunky = new RecastChunkyTriMesh();
  const navMesh = new NavMesh();
  const free = (): void => {
    verts.destroy();
    tris.destroy();
    Raw.destroy(chunky.raw);
    Raw.destroy(context.raw);
  };
  const [bbMin, bbMax] = bounds;
  const { config: rcConfig, tileWidth, tileHeight, tcs, orig, maxTiles, maxPolysPerTile } = buildTiledNavMeshRcConfig({ recastConfig: cfg, navMeshBounds: [bbMin, bbMax] });
  const params = NavMeshParams.create({ orig, tileWidth: cfg.tileSize * cfg.cs, tileHeight: cfg.tileSize * cfg.cs, maxTiles, maxPolys: maxPolysPerTile });
  const ok = navMesh.initTiled(params);
  Raw.destroy(params.raw);
  if (!ok || !chunky.init(verts, tris, indices.length / 3, cfg.chunkyTriMeshTrisPerChunk)) {
    free();
    Raw.destroy(rcConfig);
    navMesh.destroy();
    return { success: false, error: ok ? 'could not build the chunky triangle mesh' : 'could not initialise the tiled navmesh' };
  }
  const total = tileWidth * tileHeight;
  const options = { offMeshConnections: cfg.offMeshConnections, buildBvTree: cfg.buildBvTree };
  for (let y = 0; y < tileHeight; y++) {
    for (let x = 0; x < tileWidth; x++) {
      const tile = {
        x, y,
        bmin: [bbMin[0] + x * tcs, bbMin[1], bbMin[2] + y * tcs] as [number, number, number],
        bmax: [bbMin[0] + (x + 1) * tcs, bbMax[1], bbMin[2] + (y + 1) * tcs] as [number, number, number],
      };
      const r = generateTileNavMeshData(verts, tris, rcConfig, chunky, tile, options, false, context);
      if (r.success && r.data) {
        navMesh.removeTile(navMesh.getTileRefAt(x, y, 0));
        const added = navMesh.addTile(r.data, Detour.DT_TILE_FREE_DATA, 0);
        if (statusFailed(added.status)) r.data.destroy();
      }
      onTile(y * tileWidth + x + 1, total);
    }
  }
  free();
  Raw.destroy(rcConfig);
  return { success: true, navMesh };
}
