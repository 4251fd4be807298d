/**
 * The minimal world every page and test stands on (DESIGN.md section 8): characters, each
 * with a coordinator, a root placement and its own random stream, stepped at a fixed rate
 * of simulated time from the scene's seed. Later layers (navigation, behavior, workers)
 * extend this world rather than build another.
 */
import type { ClipLibrary } from '../clip/index.ts';
import { coordinatorArenaBytes, CoordinatorShared, createCoordinator, sharedArenaBytes, type Coordinator, type CoordinatorSnapshot, type GroundQuery, type PoseNodeRegistry, type RootClaim, type RootState, type StepClock } from '../coordinator/index.ts';
import { createSceneNavigation, type NavSnapshot, type SceneNavigation, type SceneNavigationOptions } from '../nav/index.ts';
import { compilePoseGraph } from '../posegraph/index.ts';
import { createWasmPoseArena, isWasmSimdSupported, wasmClipBytes, type Pose, type WasmPoseArena } from '../pose/index.ts';
import { skeletonForType, validateWorldScene, type WorldSceneDef } from '../scene/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../skeleton/index.ts';
import { compareById, createPoseHasher, type PoseHasher } from './pose-hash.ts';
import { rngForStream, type Rng } from './rng.ts';

/** What a world needs besides its scene: the node registry and the clip library. */
export interface WorldEnv {
  readonly registry: PoseNodeRegistry;
  readonly clips: ClipLibrary;
  /** Pose and navigation rate in Hz; default 60. */
  readonly rate?: number;
  /**
   * The blend kernel: 'wasm' (SIMD, poses in one WebAssembly arena per world) or 'js'. Both
   * give the same poses bit for bit. Default: 'wasm' where the engine has WebAssembly SIMD.
   */
  readonly poseKernel?: 'wasm' | 'js';
  /**
   * Navigation for scenes with an environment: the navigator factories ('recast' comes from
   * src/nav-recast, so core stays library-free; 'simple' is built in), a mesh file resolver
   * and layer options.
   */
  readonly navigation?: SceneNavigationOptions;
  /** The ground height field choreographers sample for leg IK (default: the plane y = 0). */
  readonly ground?: GroundQuery;
  /** Morph target names of each character type's model, by type id (for the face choreographer). */
  readonly morphTargets?: Readonly<Record<string, readonly string[]>>;
}

/** One character in the world. */
export interface WorldCharacter {
  readonly id: string;
  readonly typeId: string;
  readonly skeleton: SkeletonDef;
  readonly coordinator: Coordinator;
  readonly root: RootState;
  readonly rng: Rng;
  /** The final local pose (the coordinator's). */
  readonly pose: Pose;
  /** Model-space translations of the final pose, 3 per joint, refreshed every step. */
  readonly worldT: Float32Array;
  /** Model-space rotations of the final pose, 4 per joint, refreshed every step. */
  readonly worldR: Float32Array;
}

/** A plain-data snapshot of the whole world. */
export interface WorldSnapshot {
  readonly frame: number;
  readonly characters: readonly {
    readonly rng: Uint32Array;
    readonly position: Float64Array;
    readonly velocity: Float64Array;
    readonly heading: number;
    readonly angularVelocity: number;
    /** True while a choreographer's root-motion request holds the root. */
    readonly rootClaimed: boolean;
    readonly coordinator: CoordinatorSnapshot;
  }[];
  /** Navigation's place in its input log (restore replays navigation up to it). */
  readonly navigation?: NavSnapshot;
}

/** The world. */
export interface World {
  /** Steps of 1 / rate seconds taken so far. */
  readonly frame: number;
  /** Simulated seconds: frame / rate, exactly. */
  readonly time: number;
  readonly rate: number;
  /** Characters in id order. */
  readonly characters: readonly WorldCharacter[];
  character(id: string): WorldCharacter | undefined;
  /** Runs n fixed steps (default 1). */
  step(nFrames?: number): void;
  /** The pose hash of DESIGN.md section 8 over every character (see pose-hash.ts). */
  poseHash(): number;
  snapshot(): WorldSnapshot;
  restore(snapshot: WorldSnapshot): void;
  /** Puts the world back where it was built: frame 0, from a snapshot taken then. */
  restoreStart(): void;
  /**
   * Navigation, when the scene has an environment: stepped before the coordinators each
   * frame, it writes the roots of characters with a `nav` block.
   */
  readonly navigation: SceneNavigation | undefined;
  /** Which blend kernel the coordinators run. */
  readonly poseKernel: 'wasm' | 'js';
  /** Frees the coordinators' native objects (ragdoll physics), the pose arena and navigation; the world must not be stepped afterwards. */
  dispose(): void;
}

/**
 * The pose hash of DESIGN.md section 8 over characters in id order: each one's id, final
 * local pose (t and r as float32 bits) and root position and heading (rounded to float32).
 * Any world built from the same characters, in one thread or several, hashes with this.
 */
export function hashWorldCharacters(hasher: PoseHasher, characters: readonly Pick<WorldCharacter, 'id' | 'pose' | 'root'>[]): number {
  hasher.reset();
  for (let i = 0; i < characters.length; i++) {
    const c = characters[i];
    hasher.addString(c.id);
    hasher.addFloat32Array(c.pose.t);
    hasher.addFloat32Array(c.pose.r);
    for (let k = 0; k < 3; k++) hasher.addFloat(c.root.position[k]);
    hasher.addFloat(c.root.heading);
  }
  return hasher.value();
}

/**
 * Hands a character's navigation agent to a root claim and back: while a choreographer's
 * root-motion request holds the root, navigation holds the agent where the root is; the
 * frame it ends, the agent is navigation's again. `claimed[i]` remembers which. Shared by
 * every world (one thread, or coordinators in pose workers). Allocates: no.
 */
export function holdForClaim(navigation: SceneNavigation | undefined, id: string, active: boolean, position: Float64Array, claimed: Uint8Array, i: number): void {
  if (active) {
    navigation?.holdAgent(id, position);
    claimed[i] = 1;
  } else if (claimed[i] === 1) {
    navigation?.holdAgent(id, null); // hand the root back to navigation
    claimed[i] = 0;
  }
}

function unknownType(typeId: string): never {
  throw new Error(`[world] unknown character type "${typeId}"`);
}

/**
 * Moves a root where a choreographer's root-motion request puts it, with the velocity and
 * angular velocity that move implies. Allocates: no.
 */
function applyRootClaim(root: RootState, claim: RootClaim, dt: number): void {
  const p = root.position, v = root.velocity, q = claim.position;
  for (let k = 0; k < 3; k++) {
    v[k] = (q[k] - p[k]) / dt;
    p[k] = q[k];
  }
  let turn = claim.heading - root.heading;
  if (turn >= Math.PI || turn < -Math.PI) turn -= 2 * Math.PI * Math.floor((turn + Math.PI) / (2 * Math.PI));
  root.angularVelocity = turn / dt;
  root.heading = claim.heading;
}

/**
 * Builds a world from a scene. The scene is validated first; an invalid scene is a
 * programmer error here (validate with validateWorldScene and show its diagnostics before).
 */
export function createWorld(sceneInput: unknown, env: WorldEnv): World {
  const validation = validateWorldScene(sceneInput, env.registry);
  if (!validation.ok) {
    const first = validation.diagnostics[0];
    throw new Error(`[world] invalid scene: ${first.code} at ${first.path.join('.')}: ${first.message}`);
  }
  const scene: WorldSceneDef = validation.scene;
  const rate = env.rate ?? 60;
  const dt = 1 / rate;
  // One skeleton and compiled plan per character type and standing height: each type at its
  // own height, plus one more for each height characters give in place of their type's.
  const typeDefs = new Map(scene.characterTypes.map((t) => [t.id, t] as const));
  const types = new Map<string, { readonly skeleton: SkeletonDef; readonly plan: ReturnType<typeof compilePoseGraph> }>();
  const bindType = (typeId: string, height?: number) => {
    const t = typeDefs.get(typeId) ?? unknownType(typeId);
    const key = height === undefined ? typeId : `${typeId}@${height}`;
    let bound = types.get(key);
    if (bound === undefined) {
      const skeleton = skeletonForType(t, height);
      bound = { skeleton, plan: compilePoseGraph(t.posegraph, env.registry, skeleton) };
      types.set(key, bound);
    }
    return bound;
  };
  for (const t of scene.characterTypes) bindType(t.id);
  const sorted = [...scene.characters].sort(compareById);
  for (const c of sorted) bindType(c.type, c.height);
  const poseKernel = env.poseKernel ?? (isWasmSimdSupported() ? 'wasm' : 'js');
  // The arena holds every pose slot and every clip the characters may bind (once per clip
  // and skeleton), so it is sized for all of them up front: it never grows.
  let arenaBytes = 65536;
  for (const c of sorted) arenaBytes += coordinatorArenaBytes(bindType(c.type, c.height).plan);
  for (const name of env.clips.names()) {
    const clip = env.clips.get(name);
    if (clip) arenaBytes += types.size * wasmClipBytes(clip.nFrames, clip.joints.length, clip.t !== undefined);
  }
  for (const t of types.values()) arenaBytes += sharedArenaBytes(t.skeleton.parents.length);
  const arena = poseKernel === 'wasm' ? createWasmPoseArena({ capacityBytes: arenaBytes }) : undefined;
  const shared = new CoordinatorShared(arena);
  /** Character c's coordinator with its parameters set, in `kernel` memory (the world's, or none: JS and data of its own). */
  const coordinatorFor = (c: (typeof sorted)[number], kernel: { arena?: WasmPoseArena; shared?: CoordinatorShared }): Coordinator => {
    const type = bindType(c.type, c.height);
    const coordinator = createCoordinator(type.plan, {
      registry: env.registry, skeleton: type.skeleton, clips: env.clips, ...kernel, ground: env.ground, morphTargets: env.morphTargets?.[c.type],
    });
    for (const [name, value] of Object.entries(c.params ?? {})) coordinator.setParamNow(name, value);
    return coordinator;
  };
  const characters: WorldCharacter[] = sorted
    .map((c) => {
      const type = bindType(c.type, c.height);
      const coordinator = coordinatorFor(c, { arena, shared });
      const n = type.skeleton.parents.length;
      return {
        id: c.id, typeId: c.type, skeleton: type.skeleton, coordinator,
        root: { position: Float64Array.from(c.position), velocity: new Float64Array(3), heading: c.heading, angularVelocity: 0 },
        rng: rngForStream(scene.seed, c.id),
        pose: coordinator.finalPose,
        worldT: new Float32Array(3 * n),
        worldR: new Float32Array(4 * n),
      };
    });
  const byId = new Map(characters.map((c) => [c.id, c]));
  const navigation = scene.environment
    ? createSceneNavigation(scene.environment, characters.map((c, i) => ({ id: c.id, nav: sorted[i].nav, root: c.root })), { ...env.navigation, rate })
    : undefined;
  /** Per character: 1 while a choreographer's root-motion request holds its root. */
  const claimed = new Uint8Array(characters.length);
  const hasher = createPoseHasher();
  let frame = 0;
  const clock: StepClock = { dt, time: 0, frame: 0 };

  const refreshWorldTransforms = (): void => {
    for (let i = 0; i < characters.length; i++) {
      const c = characters[i];
      computeWorldTransforms(c.skeleton, c.pose.t, c.pose.r, c.worldT, c.worldR);
    }
  };
  refreshWorldTransforms();
  const snapshot = (): WorldSnapshot => ({
    frame,
    characters: characters.map((c, i) => ({
      rng: c.rng.state(), position: c.root.position.slice(), velocity: c.root.velocity.slice(),
      heading: c.root.heading, angularVelocity: c.root.angularVelocity, rootClaimed: claimed[i] === 1,
      coordinator: c.coordinator.snapshot(),
    })),
    navigation: navigation?.snapshot(),
  });
  /** Puts character i's random stream and root back to `r`. */
  const restoreRoot = (i: number, r: Pick<WorldSnapshot['characters'][number], 'rng' | 'position' | 'velocity' | 'heading' | 'angularVelocity'>): void => {
    const c = characters[i];
    c.rng.setState(r.rng);
    c.root.position.set(r.position);
    c.root.velocity.set(r.velocity);
    c.root.heading = r.heading;
    c.root.angularVelocity = r.angularVelocity;
  };
  const restore = (s: WorldSnapshot): void => {
    if (navigation && s.navigation) navigation.restore(s.navigation);
    frame = s.frame;
    s.characters.forEach((cs, i) => {
      restoreRoot(i, cs);
      claimed[i] = cs.rootClaimed ? 1 : 0;
      characters[i].coordinator.restore(cs.coordinator);
    });
    refreshWorldTransforms();
  };
  // Where restoreStart goes back to: the roots, random streams and navigation as they were, and
  // each coordinator as a fresh one over the same plan, made when needed, one at a time (a copy
  // of every coordinator's first state, kept all along, would cost tens of KiB a character).
  const startRoots = characters.map((c) => ({ rng: c.rng.state(), position: c.root.position.slice(), velocity: c.root.velocity.slice(), heading: c.root.heading, angularVelocity: c.root.angularVelocity }));
  const startNavigation = navigation?.snapshot();
  const restoreStart = (): void => {
    if (navigation && startNavigation) navigation.restore(startNavigation);
    frame = 0;
    characters.forEach((c, i) => {
      restoreRoot(i, startRoots[i]);
      claimed[i] = 0;
      // JS kernel and data of its own: the same first state, nothing left in the world's arena
      const fresh = coordinatorFor(sorted[i], {});
      c.coordinator.restore(fresh.snapshot());
      fresh.dispose();
    });
    refreshWorldTransforms();
  };

  return {
    get frame() { return frame; },
    get time() { return frame / rate; },
    rate,
    characters,
    character: (id) => byId.get(id),
    step(nFrames = 1) {
      for (let f = 0; f < nFrames; f++) {
        clock.time = frame / rate;
        clock.frame = frame;
        navigation?.step(clock);
        for (let i = 0; i < characters.length; i++) {
          const c = characters[i];
          c.coordinator.update(clock, c.root, c.rng);
          const claim = c.coordinator.rootClaim;
          if (claim.active) applyRootClaim(c.root, claim, dt);
          holdForClaim(navigation, c.id, claim.active, c.root.position, claimed, i);
        }
        frame++;
      }
      refreshWorldTransforms();
    },
    poseHash: () => hashWorldCharacters(hasher, characters),
    snapshot,
    navigation,
    poseKernel,
    dispose() {
      for (const c of characters) c.coordinator.dispose();
      navigation?.dispose();
      arena?.dispose();
    },
    restore,
    restoreStart,
  };
}
