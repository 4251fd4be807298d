/** The recast-navigation-js Navigator (imports src/core only, besides the library). */
export * from './recast-navigator.ts';
export * from './recast-build.ts';
export * from './navmesh-worker-protocol.ts';
export * from './tiled-build.ts';
