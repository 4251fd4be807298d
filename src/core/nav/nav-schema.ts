/**
 * The navigation parts of the scene document (DESIGN.md sections 6 and 9): the environment
 * (walkable ground, box obstacles, walkable meshes, off-mesh links, navmesh build parameters,
 * which navigator runs it, an optional stored navmesh) and each character's `nav` block. All
 * of it is optional in the scene, so documents written before navigation existed still parse.
 * Lengths are metres, times seconds, angles radians (rates in radians per second).
 */
import { z } from '../zod.ts';

const Vec3 = z.tuple([z.number().finite(), z.number().finite(), z.number().finite()]);
const Vec2 = z.tuple([z.number().finite(), z.number().finite()]);
const Id = z.string().min(1).max(128);

/** The walkable ground: an axis-aligned rectangle in x and z at height y. */
export const NavGroundSchema = z.strictObject({
  /** Smallest x and z corner, metres. */
  min: Vec2,
  /** Largest x and z corner, metres. */
  max: Vec2,
  /** Height of the ground plane, metres. Default 0. */
  y: z.number().finite().default(0),
});

/** A box obstacle: centre, full size and rotation about +Y (radians). */
export const NavBoxSchema = z.strictObject({
  /** Stable id; needed to move or remove the box at run time. */
  id: Id.optional(),
  /** Centre in metres. */
  center: Vec3,
  /** Full size along the box's own x, y and z, metres (each > 0). */
  size: z.tuple([z.number().finite().positive(), z.number().finite().positive(), z.number().finite().positive()]),
  /** Rotation about +Y in radians. Default 0. */
  rotationY: z.number().finite().default(0),
});

/** Walkable geometry from a mesh: a file reference (OBJ or glTF) or inline OBJ text. */
export const NavMeshSourceSchema = z.strictObject({
  id: Id.optional(),
  /** File reference, resolved by the host (relative to the scene file in Node). */
  src: z.string().min(1).max(2048).optional(),
  /** Inline Wavefront OBJ text (at most 8 MB). */
  obj: z.string().max(8 * 1024 * 1024).optional(),
  /** 'obj' or 'gltf'; by default from the file extension, 'obj' for inline text. */
  format: z.enum(['obj', 'gltf']).optional(),
  /** Translation applied after scaling, metres. */
  position: Vec3.default([0, 0, 0]),
  /** Uniform scale. Default 1. */
  scale: z.number().finite().positive().default(1),
}).refine((m) => (m.src === undefined) !== (m.obj === undefined), { message: 'a mesh needs exactly one of src and obj' });

/** An off-mesh link (a jump, a ladder): two points the navmesh joins directly. */
export const NavOffMeshLinkSchema = z.strictObject({
  start: Vec3,
  end: Vec3,
  /** Radius of the end points, metres. Default 0.4. */
  radius: z.number().finite().positive().default(0.4),
  /** Whether the link can be taken from end to start as well. Default true. */
  bidirectional: z.boolean().default(true),
});

/**
 * Navmesh build parameters in world units (the recast implementation converts them to
 * voxels). `mode`: 'solo' (one tile), 'tiled' (tiles, for large levels) or 'tilecache'
 * (tiles whose box obstacles can be added, moved and removed while the scene runs).
 */
export const NavBuildParamsSchema = z.strictObject({
  mode: z.enum(['solo', 'tiled', 'tilecache']).default('solo'),
  /** Voxel size in x and z, metres. Default 0.1. */
  cellSize: z.number().finite().min(0.01).max(2).default(0.1),
  /** Voxel size in y, metres. Default 0.1. */
  cellHeight: z.number().finite().min(0.01).max(2).default(0.1),
  /** Radius the navmesh is eroded by, metres. Default 0.4 (the agents' usual radius). */
  agentRadius: z.number().finite().min(0).max(5).default(0.4),
  /** Clearance an agent needs, metres. Default 1.8. */
  agentHeight: z.number().finite().min(0.1).max(10).default(1.8),
  /** Highest step an agent climbs, metres. Default 0.4. */
  agentMaxClimb: z.number().finite().min(0).max(5).default(0.4),
  /** Steepest walkable slope, degrees. Default 45. */
  agentMaxSlopeDeg: z.number().finite().min(0).max(89).default(45),
  /** Tile edge in voxels for 'tiled' and 'tilecache'. Default 48. */
  tileSizeVoxels: z.number().int().min(8).max(1024).default(48),
  /** Regions smaller than this area (m^2) are dropped. Default 0.5. */
  minRegionArea: z.number().finite().min(0).default(0.5),
  /** Regions smaller than this area (m^2) are merged into neighbours. Default 4. */
  mergeRegionArea: z.number().finite().min(0).default(4),
  /** Longest polygon edge along a border, metres. Default 12. */
  maxEdgeLength: z.number().finite().min(0).default(12),
  /** How far a simplified border may stray from the voxel contour, metres. Default: 1.3 cells (Recast's usual value). */
  maxSimplificationError: z.number().finite().min(0).optional(),
  /** Detail mesh sample distance, metres (0 turns detail sampling off). Default 0.6. */
  detailSampleDistance: z.number().finite().min(0).default(0.6),
  /** Detail mesh height error, metres. Default 0.1. */
  detailSampleMaxError: z.number().finite().min(0).default(0.1),
  /** Most box obstacles a tile cache holds (static and run-time together). Default 256. */
  maxObstacles: z.number().int().min(1).max(4096).default(256),
});

/** Crowd settings: Detour's avoidance quality presets and the navigation layer's options. */
export const NavCrowdSchema = z.strictObject({
  /** Obstacle avoidance sampling preset (Recast demo's four). Default 'high'. */
  avoidanceQuality: z.enum(['low', 'medium', 'good', 'high']).default('high'),
  /** Most agents; default: the number of characters, at least 16. */
  maxAgents: z.number().int().min(1).max(10000).optional(),
});

/** The scene's environment. */
export const NavEnvironmentSchema = z.strictObject({
  ground: NavGroundSchema.optional(),
  boxes: z.array(NavBoxSchema).max(4096).default([]),
  meshes: z.array(NavMeshSourceSchema).max(64).default([]),
  offMeshLinks: z.array(NavOffMeshLinkSchema).max(1024).default([]),
  build: NavBuildParamsSchema.default(() => NavBuildParamsSchema.parse({})),
  crowd: NavCrowdSchema.default(() => NavCrowdSchema.parse({})),
  /** Which Navigator implementation runs the scene. Default 'recast'. */
  navigator: z.enum(['recast', 'simple']).default('recast'),
  /**
   * A navmesh built before and stored with the scene (base64 of the implementation's binary
   * export, recast's navmesh or tile cache format), so a large scene opens without building.
   * Used when it loads; otherwise the navmesh is built from the geometry.
   */
  navmesh: z.string().max(64 * 1024 * 1024).regex(/^[A-Za-z0-9+/]*={0,2}$/).optional(),
});

/** How a character orients its root while it moves. */
export const NavOrientationSchema = z.enum(['face-motion', 'face-target', 'keep-heading']);

/** A character's navigation agent and its goals. */
export const CharacterNavSchema = z.strictObject({
  /** Agent radius, metres. Default 0.4. */
  radius: z.number().finite().positive().max(5).default(0.4),
  /** Agent height, metres. Default 1.8. */
  height: z.number().finite().positive().max(10).default(1.8),
  /** Top speed, m/s. Default 1.3. */
  maxSpeed: z.number().finite().positive().max(50).default(1.3),
  /** Largest change of velocity, m/s^2. Default 4. */
  maxAcceleration: z.number().finite().positive().max(500).default(4),
  /** Goal points, walked to in order. */
  goals: z.array(Vec3).max(1024).default([]),
  /** Within this distance of a goal it counts as reached, metres. Default 0.25. */
  stopRadius: z.number().finite().positive().max(10).default(0.25),
  /** Within this distance of its last goal the agent slows down, metres. Default 1.2. */
  arriveRadius: z.number().finite().positive().max(50).default(1.2),
  orientation: NavOrientationSchema.default('face-motion'),
  /** The point faced with 'face-target'. */
  faceTarget: Vec3.optional(),
  /** Fastest turn of the heading, radians per second. Default 4. */
  turnRate: z.number().finite().positive().max(100).default(4),
});

/** The environment as parsed (defaults filled in). */
export type NavEnvironmentDef = z.infer<typeof NavEnvironmentSchema>;
/** A box obstacle. */
export type NavBoxDef = z.infer<typeof NavBoxSchema>;
/** Navmesh build parameters. */
export type NavBuildParams = z.infer<typeof NavBuildParamsSchema>;
/** A mesh source. */
export type NavMeshSourceDef = z.infer<typeof NavMeshSourceSchema>;
/** An off-mesh link. */
export type NavOffMeshLinkDef = z.infer<typeof NavOffMeshLinkSchema>;
/** The walkable ground rectangle. */
export type NavGroundDef = z.infer<typeof NavGroundSchema>;
/** A character's navigation block, as parsed. */
export type CharacterNavDef = z.infer<typeof CharacterNavSchema>;
/** An orientation rule. */
export type NavOrientation = z.infer<typeof NavOrientationSchema>;
/** Crowd settings. */
export type NavCrowdDef = z.infer<typeof NavCrowdSchema>;

/** Build parameters with every default filled in. */
export function defaultNavBuildParams(overrides: Partial<NavBuildParams> = {}): NavBuildParams {
  return { ...NavBuildParamsSchema.parse({}), ...overrides };
}

/** A character's nav block with every default filled in. */
export function defaultCharacterNav(overrides: Partial<CharacterNavDef> = {}): CharacterNavDef {
  return { ...CharacterNavSchema.parse({}), ...overrides };
}
