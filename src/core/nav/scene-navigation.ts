/**
 * Navigation for a scene: builds the navigator the environment names from the walkable
 * geometry (or the stored navmesh), puts every character with a `nav` block on it as an agent,
 * and after each layer step writes the roots (position, velocity, heading, angular velocity)
 * that choreographers see, with the character's orientation rule and turning rate.
 *
 * Snapshot and restore: Detour's crowd cannot be serialized, so restore rebuilds navigation
 * from its initial state (the navmesh exported at creation) and replays the logged inputs
 * (goal changes, obstacle changes) up to the snapshot's frame. Navigation is deterministic,
 * so the restored state is exact; the cost is replaying the frames (navigation only).
 */
import type { RootState } from '../coordinator/index.ts';
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import { decodeBase64, encodeBase64 } from '../encoding/index.ts';
import { createNavLayer, type NavClock, type NavLayer, type NavLayerConfig } from './nav-layer.ts';
import { headingInto } from './nav-math.ts';

/** Scratch of orientRoot: [0..2] a direction, [3] the wanted heading. */
const orientScratch = new Float64Array(4);
import type { CharacterNavDef, NavBoxDef, NavEnvironmentDef, NavOrientation } from './nav-schema.ts';
import type { NavBuildInput, NavBuildResult, NavBuildStats, Navigator, NavigatorFactory, NavObstacleResult } from './navigator.ts';
import { createSimpleNavigator } from './simple-navigator.ts';
import { collectWalkableGeometry, type NavMeshResolver } from './walkable-geometry.ts';

/** What the host gives scene navigation. */
export interface SceneNavigationOptions {
  /** Navigator factories by the name the scene uses; 'simple' is built in. */
  readonly navigators?: Partial<Record<'recast' | 'simple', NavigatorFactory>>;
  /** Loads mesh files the environment names. */
  readonly resolveMesh?: NavMeshResolver;
  /** Navigation layer options. */
  readonly layer?: Partial<NavLayerConfig>;
  /** The world's step rate in Hz (restore replays at it); default 60. */
  readonly rate?: number;
}

/** A character as scene navigation sees it. */
export interface NavCharacterInput {
  readonly id: string;
  readonly nav?: CharacterNavDef;
  /** The world's root for this character; navigation writes it. */
  readonly root: RootState;
}

/** A snapshot of navigation: the frame and how much of the input log it has seen. */
export interface NavSnapshot {
  readonly frame: number;
  readonly logLength: number;
}

/** Scene navigation. */
export interface SceneNavigation {
  /** Build and placement problems (errors mean navigation is not running). */
  readonly diagnostics: readonly Diagnostic[];
  readonly layer: NavLayer | undefined;
  readonly navigator: Navigator | undefined;
  readonly buildStats: NavBuildStats | undefined;
  /** The agent index of a character, or -1. */
  agentOf(characterId: string): number;
  /** Replaces a character's goals (logged for restore). */
  setGoals(characterId: string, goals: readonly (readonly number[])[]): void;
  /**
   * Holds a character's agent where a choreographer puts its root (a root-motion request),
   * or hands it back with null (logged for restore, only when the held place changes).
   */
  holdAgent(characterId: string, position: ArrayLike<number> | null): void;
  addObstacle(box: NavBoxDef): NavObstacleResult;
  moveObstacle(id: number, box: NavBoxDef): NavObstacleResult;
  removeObstacle(id: number): boolean;
  /**
   * Rebuilds the navmesh from a changed environment (same navigator kind); agents keep their
   * places and goals. A failed build returns its diagnostics and leaves the previous navmesh
   * running. Logged, so restore replays it.
   */
  rebuild(env: NavEnvironmentDef): NavBuildResult;
  /** The current navmesh as base64 (for the scene's environment.navmesh), or undefined. */
  exportNavMeshBase64(): string | undefined;
  /** Steps the layer and writes the roots. */
  step(clock: NavClock): void;
  snapshot(): NavSnapshot;
  /** Rebuilds and replays to the snapshot's frame (see the file header). */
  restore(s: NavSnapshot): void;
  dispose(): void;
}

type LogEntry =
  | { frame: number; kind: 'goals'; id: string; goals: readonly (readonly number[])[] }
  | { frame: number; kind: 'add'; box: NavBoxDef }
  | { frame: number; kind: 'move'; obstacle: number; box: NavBoxDef }
  | { frame: number; kind: 'remove'; obstacle: number }
  | { frame: number; kind: 'rebuild'; env: NavEnvironmentDef }
  | { frame: number; kind: 'hold'; id: string; position: readonly number[] | null };

interface Bound {
  layer: NavLayer;
  navigator: Navigator;
  agentOfChar: Int32Array;
  stats: NavBuildStats;
}

/** A character's orientation rule: what to face and how fast to turn (radians per second). */
export interface OrientationRule {
  readonly orientation: NavOrientation;
  readonly turnRate: number;
  readonly faceTarget?: readonly number[];
}

/**
 * Turns a root toward the heading its rule wants, at most turnRate * dt, and sets its angular
 * velocity. Numbers come in objects, so no double is boxed across the call. Allocates: no.
 */
export function orientRoot(root: RootState, rule: OrientationRule, clock: { readonly dt: number }): void {
  const dt = clock.dt, turnRate = rule.turnRate, target = rule.faceTarget;
  const v = orientScratch;
  v[3] = root.heading;
  if (rule.orientation === 'face-motion') {
    v[0] = root.velocity[0]; v[2] = root.velocity[2];
    if (v[0] * v[0] + v[2] * v[2] > 0.01) headingInto(v, 0, v, 3);
  } else if (rule.orientation === 'face-target' && target) {
    v[0] = target[0] - root.position[0]; v[2] = target[2] - root.position[2];
    if (v[0] * v[0] + v[2] * v[2] > 1e-6) headingInto(v, 0, v, 3);
  }
  // The turn toward the wanted heading, wrapped into [-pi, pi) (wrapAngle, written out).
  let delta = v[3] - root.heading;
  if (delta >= Math.PI || delta < -Math.PI) delta -= 2 * Math.PI * Math.floor((delta + Math.PI) / (2 * Math.PI));
  const limit = turnRate * dt;
  const turn = delta > limit ? limit : delta < -limit ? -limit : delta;
  let h = root.heading + turn;
  if (h >= Math.PI || h < -Math.PI) h -= 2 * Math.PI * Math.floor((h + Math.PI) / (2 * Math.PI));
  root.heading = h;
  root.angularVelocity = turn / dt;
}

/** Builds navigation for a scene's environment and characters. Never throws on bad levels. */
export function createSceneNavigation(env: NavEnvironmentDef, characters: readonly NavCharacterInput[], options: SceneNavigationOptions = {}): SceneNavigation {
  const diagnostics: Diagnostic[] = [];
  const factory = env.navigator === 'simple' ? (options.navigators?.simple ?? (() => createSimpleNavigator())) : options.navigators?.recast;
  const navChars = characters.filter((c) => c.nav !== undefined);
  const geometry = collectWalkableGeometry(env, options.resolveMesh);
  diagnostics.push(...geometry.diagnostics);
  const stored = env.navmesh !== undefined ? decodeBase64(env.navmesh) : undefined;
  const maxAgents = env.crowd.maxAgents ?? Math.max(16, navChars.length);
  const maxAgentRadius = Math.max(0.5, ...navChars.map((c) => c.nav?.radius ?? 0));
  const inputFor = (e: NavEnvironmentDef, triangles = collectWalkableGeometry(e, options.resolveMesh).triangles): NavBuildInput => ({
    triangles, ground: e.ground, boxes: e.boxes, offMeshLinks: e.offMeshLinks, params: e.build, crowd: e.crowd, maxAgents, maxAgentRadius,
  });
  const baseInput: NavBuildInput = { ...inputFor(env, geometry.triangles), stored };
  const log: LogEntry[] = [];
  let initialExport: Uint8Array | undefined;
  let bound: Bound | undefined;
  let frameNow = 0;
  const rate = options.rate ?? 60;
  const initialRoots = characters.map((c) => ({ position: c.root.position.slice(), heading: c.root.heading }));

  const bind = (input: NavBuildInput, report: boolean): Bound | undefined => {
    if (!factory) {
      if (report) diagnostics.push(diagnostic('nav/unknown-navigator', ['environment', 'navigator'], `the host gave no '${env.navigator}' navigator`));
      return undefined;
    }
    const navigator = factory();
    const built = navigator.build(input);
    if (report) diagnostics.push(...built.diagnostics);
    if (!built.ok) { navigator.destroy(); return undefined; }
    const layer = createNavLayer(navigator, baseInput.maxAgents, options.layer);
    const agentOfChar = new Int32Array(characters.length).fill(-1);
    characters.forEach((c, ci) => {
      if (!c.nav) return;
      const n = c.nav;
      const added = layer.addAgent({ id: c.id, position: c.root.position, radius: n.radius, height: n.height, maxSpeed: n.maxSpeed, maxAcceleration: n.maxAcceleration, stopRadius: n.stopRadius, arriveRadius: n.arriveRadius, goals: n.goals });
      if (report) diagnostics.push(...added.diagnostics);
      agentOfChar[ci] = added.index;
    });
    return { layer, navigator, agentOfChar, stats: built.stats };
  };

  if (geometry.diagnostics.every((d) => d.severity !== 'error')) {
    bound = bind(baseInput, true);
    if (bound && stored && !bound.stats.fromStored) {
      diagnostics.push(diagnostic('nav/stored-navmesh-invalid', ['environment', 'navmesh'], 'the stored navmesh was not used; it was built from the geometry'));
    }
    initialExport = bound?.navigator.exportNavMesh();
  }
  const charIndex = new Map(characters.map((c, i) => [c.id, i]));
  /** Per character: where its agent is held, or null (the last hold logged). */
  const heldAt: (readonly number[] | null)[] = characters.map(() => null);

  const writeRoots = (clock: { readonly dt: number }): void => {
    if (!bound) return;
    const a = bound.layer.agents;
    for (let ci = 0; ci < characters.length; ci++) {
      const ai = bound.agentOfChar[ci];
      if (ai < 0) continue;
      const c = characters[ci];
      const root = c.root;
      for (let k = 0; k < 3; k++) { root.position[k] = a.pos[3 * ai + k]; root.velocity[k] = a.vel[3 * ai + k]; }
      orientRoot(root, c.nav as CharacterNavDef, clock);
    }
  };

  const apply = (e: LogEntry): void => {
    if (!bound) return;
    if (e.kind === 'goals') {
      const ci = charIndex.get(e.id);
      const ai = ci === undefined ? -1 : bound.agentOfChar[ci];
      if (ai >= 0) bound.layer.setGoals(ai, e.goals);
    } else if (e.kind === 'add') bound.navigator.addObstacle(e.box);
    else if (e.kind === 'move') bound.navigator.moveObstacle(e.obstacle, e.box);
    else if (e.kind === 'remove') bound.navigator.removeObstacle(e.obstacle);
    else if (e.kind === 'hold') {
      const ci = charIndex.get(e.id);
      if (ci === undefined) return;
      heldAt[ci] = e.position;
      if (bound.agentOfChar[ci] >= 0) bound.layer.hold(bound.agentOfChar[ci], e.position);
    }
    else if (bound.navigator.build(inputFor(e.env)).ok) bound.layer.replanAll();
  };

  const nav: SceneNavigation = {
    diagnostics,
    get layer() { return bound?.layer; },
    get navigator() { return bound?.navigator; },
    get buildStats() { return bound?.stats; },
    agentOf(id) {
      const ci = charIndex.get(id);
      return ci === undefined || !bound ? -1 : bound.agentOfChar[ci];
    },
    setGoals(id, goals) {
      const e: LogEntry = { frame: frameNow, kind: 'goals', id, goals: goals.map((g) => [g[0], g[1], g[2]]) };
      log.push(e);
      apply(e);
    },
    holdAgent(id, position) {
      const ci = charIndex.get(id);
      if (ci === undefined || !bound || bound.agentOfChar[ci] < 0) return;
      const last = heldAt[ci];
      if (position === null ? last === null : last !== null && last[0] === position[0] && last[1] === position[1] && last[2] === position[2]) return;
      const e: LogEntry = { frame: frameNow, kind: 'hold', id, position: position === null ? null : [position[0], position[1], position[2]] };
      log.push(e);
      apply(e);
    },
    addObstacle(box) {
      log.push({ frame: frameNow, kind: 'add', box });
      return bound ? bound.navigator.addObstacle(box) : { ok: false, diagnostic: diagnostic('nav/build-failed', ['environment'], 'navigation is not running') };
    },
    moveObstacle(id, box) {
      log.push({ frame: frameNow, kind: 'move', obstacle: id, box });
      return bound ? bound.navigator.moveObstacle(id, box) : { ok: false, diagnostic: diagnostic('nav/build-failed', ['environment'], 'navigation is not running') };
    },
    removeObstacle(id) {
      log.push({ frame: frameNow, kind: 'remove', obstacle: id });
      return bound ? bound.navigator.removeObstacle(id) : false;
    },
    rebuild(e) {
      if (!bound) return { ok: false, diagnostics: [diagnostic('nav/build-failed', ['environment'], 'navigation is not running; create it again from the scene')] };
      const geo = collectWalkableGeometry(e, options.resolveMesh);
      if (geo.diagnostics.some((d) => d.severity === 'error')) return { ok: false, diagnostics: geo.diagnostics };
      const r = bound.navigator.build(inputFor(e, geo.triangles));
      if (r.ok) {
        log.push({ frame: frameNow, kind: 'rebuild', env: e });
        bound.layer.replanAll();
      }
      return r;
    },
    exportNavMeshBase64() {
      const bytes = bound?.navigator.exportNavMesh();
      return bytes ? encodeBase64(bytes) : undefined;
    },
    step(clock) {
      frameNow = clock.frame + 1;
      if (!bound) return;
      bound.layer.step(clock);
      writeRoots(clock);
    },
    snapshot: () => ({ frame: frameNow, logLength: log.length }),
    restore(s) {
      if (!bound) return;
      const dt = 1 / rate;
      const keep = log.filter((e, i) => i < s.logLength && e.frame <= s.frame);
      bound.layer.dispose();
      bound.navigator.destroy();
      // Back to the initial roots, then replay. The world restores its own roots afterwards.
      characters.forEach((c, i) => {
        c.root.position.set(initialRoots[i].position);
        c.root.velocity.fill(0);
        c.root.heading = initialRoots[i].heading;
        c.root.angularVelocity = 0;
      });
      bound = bind({ ...baseInput, stored: initialExport ?? baseInput.stored }, false);
      log.length = 0;
      heldAt.fill(null);
      let li = 0;
      for (let f = 0; f < s.frame; f++) {
        while (li < keep.length && keep[li].frame <= f) { log.push(keep[li]); apply(keep[li]); li++; }
        frameNow = f + 1;
        if (bound) {
          const clock = { dt, frame: f, time: f / rate };
          bound.layer.step(clock);
          writeRoots(clock);
        }
      }
      while (li < keep.length) { log.push(keep[li]); apply(keep[li]); li++; }
      frameNow = s.frame;
    },
    dispose() {
      if (!bound) return;
      bound.layer.dispose();
      bound.navigator.destroy();
      bound = undefined;
    },
  };
  return nav;
}
