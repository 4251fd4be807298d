/**
 * Everything the editor's viewport draws of one running scene, apart from the renderer and
 * the camera: the environment, the characters, the objects, the pick proxies, the overlays
 * and the selection highlight, under one group. It needs no WebGL, so Node tests build it
 * and read what it would draw. Built again when the viewport is given another simulation.
 */
import * as THREE from 'three';
import { createEnvironmentMeshes, disposeMeshes } from '../../runtime/embed/scene-props-view.ts';
import type { SceneDocument, SceneSimulation } from '../../runtime/scene/index.ts';
import { createCharacterViews, type CharacterViews } from './character-views.ts';
import { contributionRows, type ContributionRow } from './contributions.ts';
import { createContributionsOverlay } from './contributions-overlay.ts';
import { createHeldOverlay } from './held-overlay.ts';
import { createNavmeshOverlay } from './navmesh-overlay.ts';
import { createObjectViews, type ObjectViews } from './object-views.ts';
import { OVERLAY_NAMES, type Overlay, type OverlayFrame, type OverlayName, type OverlayState } from './overlay.ts';
import { createPathsOverlay } from './paths-overlay.ts';
import type { PickProxy, PickTarget } from './pick-proxies.ts';
import { createSelectionMarker } from './selection-marker.ts';
import { createShadowsOverlay } from './shadows-overlay.ts';
import { createSpeechOverlay } from './speech-overlay.ts';
import { createTriggersOverlay } from './triggers-overlay.ts';

/** What the content is built from. */
export interface ViewportContentOptions {
  readonly sim: SceneSimulation;
  readonly doc: SceneDocument;
  /** The element over the canvas that speech bubbles go in (none: no speech overlay). */
  readonly labels?: HTMLElement;
}

/** The content of a viewport. */
export interface ViewportContent {
  /** Add it to the scene. */
  readonly root: THREE.Group;
  readonly characters: CharacterViews;
  readonly objects: ObjectViews;
  /** Every pick proxy: characters first, then smart objects and props. */
  readonly proxies: readonly PickProxy[];
  /** The overlays by name (speech only with a labels element). */
  readonly overlays: Readonly<Partial<Record<OverlayName, Overlay>>>;
  /** The proxy of a pickable thing, or undefined. */
  proxyOf(target: PickTarget): PickProxy | undefined;
  /** Which overlays show. */
  setOverlays(state: OverlayState): void;
  /** What is highlighted (and whose shadows and contributions show). */
  setSelection(target: PickTarget | null): void;
  /** Draws `target` at (x, z) while it is dragged; null ends that. */
  setDragged(target: PickTarget | null, x?: number, z?: number): void;
  /** Brings everything up to the simulation's current frame. Allocates: no. */
  update(camera: THREE.PerspectiveCamera, width: number, height: number): void;
  /** The contributions table of a character (undefined: no such character). */
  contributions(characterId: string): ContributionRow[] | undefined;
  dispose(): void;
}

/** Builds the content for a simulation of `doc`. Bind-time: allocates. */
export function createViewportContent(options: ViewportContentOptions): ViewportContent {
  const { sim, doc } = options;
  const root = new THREE.Group();
  root.name = 'viewport-content';
  const environment = createEnvironmentMeshes(doc);
  for (const m of environment) root.add(m);
  const characters = createCharacterViews(sim.world.characters, root);
  const objects = createObjectViews(doc, sim, root);
  const characterById = characters.byId;
  const overlays: Partial<Record<OverlayName, Overlay>> = {
    shadows: createShadowsOverlay(characters.entries),
    contributions: createContributionsOverlay(),
    navmesh: createNavmeshOverlay(sim.world.navigation),
    paths: createPathsOverlay(sim.world.navigation, characters.entries),
    triggers: createTriggersOverlay(doc, characterById),
    held: createHeldOverlay(objects, characterById),
    ...(options.labels !== undefined ? { speech: createSpeechOverlay(sim, characters.entries, options.labels) } : {}),
  };
  const active: Overlay[] = [];
  for (const name of OVERLAY_NAMES) {
    const o = overlays[name];
    if (o === undefined) continue;
    o.object.visible = false;
    root.add(o.object);
  }
  const marker = createSelectionMarker();
  root.add(marker.object);
  const proxies: PickProxy[] = [...characters.entries.map((e) => e.proxy), ...objects.entries.map((e) => e.proxy)];
  const proxyByKey = new Map(proxies.map((p) => [`${p.target.kind}:${p.target.id}`, p] as const));
  const proxyOf = (t: PickTarget): PickProxy | undefined => proxyByKey.get(`${t.kind}:${t.id}`);
  let selectedProxy: PickProxy | undefined;
  const frame: { selected: OverlayFrame['selected']; time: number; camera: THREE.PerspectiveCamera; width: number; height: number } = {
    selected: undefined, time: 0, camera: new THREE.PerspectiveCamera(), width: 1, height: 1,
  };

  return {
    root, characters, objects, proxies, overlays, proxyOf,
    setOverlays(state) {
      active.length = 0;
      for (const name of OVERLAY_NAMES) {
        const o = overlays[name];
        if (o === undefined) continue;
        if (o.object.visible && !state[name]) o.hide?.();
        o.object.visible = state[name];
        if (state[name]) active.push(o);
      }
    },
    setSelection(target) {
      selectedProxy = target === null ? undefined : proxyOf(target);
      frame.selected = target?.kind === 'character' ? characters.byId(target.id) : undefined;
    },
    setDragged(target, x = 0, z = 0) {
      const c = target?.kind === 'character' ? characters.byId(target.id) : undefined;
      characters.setDragged(c === undefined ? -1 : c.index, x, z);
      const o = target !== null && target.kind !== 'character' ? objects.find(target.kind, target.id) : undefined;
      objects.setDragged(o === undefined ? -1 : objects.entries.indexOf(o), x, z);
    },
    update(camera, width, height) {
      characters.update();
      objects.update();
      frame.time = sim.time; frame.camera = camera; frame.width = width; frame.height = height;
      for (let i = 0; i < active.length; i++) active[i].update(frame);
      marker.update(selectedProxy);
    },
    contributions(characterId) {
      const c = sim.world.character(characterId);
      return c === undefined ? undefined : contributionRows(c.coordinator, c.skeleton);
    },
    dispose() {
      for (const name of OVERLAY_NAMES) overlays[name]?.dispose();
      marker.dispose();
      characters.dispose();
      objects.dispose();
      disposeMeshes(environment);
      root.removeFromParent();
    },
  };
}
