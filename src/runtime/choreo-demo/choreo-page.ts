/**
 * The choreographers page (choreographers.html): the default character type walking a circle
 * while waving, gazing at a moving target (yellow) and reaching for another (red), with
 * buttons for sit, stand, push, jump and wave. `?solo=<name>` runs one choreographer alone
 * (see DEMO_SOLOS; `?solo=three` shows the three.js adapter character type); `?test` runs no loop and exposes `window.__choreo` for fixed-time
 * screenshots (e2e/choreographers.spec.ts).
 */
import * as THREE from 'three';
import { createStandardRegistry } from '../../choreographers/index.ts';
import { loadRapier } from '../../choreographers/physical-reaction/index.ts';
import { createClipLibrary } from '../../core/clip/index.ts';
import { createReferenceHumanoid } from '../../core/skeleton/index.ts';
import { createFixedStepLoop } from '../../core/world/index.ts';
import { createBuiltinClips, sitGeometry } from '../../assets/clips/index.ts';
import { createSkeletonView, createViewer } from '../../viewer/index.ts';
import { threeCcdIkType } from '../../choreographers/three-ccdik/index.ts';
import { threeMixerType } from '../../choreographers/three-mixer/index.ts';
import defaultType from '../../../public/assets/character-types/default.json' with { type: 'json' };
import threeAdapterType from '../../../public/assets/character-types/three-adapter.json' with { type: 'json' };
import { createChoreoDirector, DEMO_SOLOS, type ChoreoDirector, type DemoAction, type DemoSolo } from './choreo-director.ts';

/** `window.__choreo` under `?test`. */
export interface ChoreoTestHook {
  readonly ready: Promise<void>;
  /** Steps n frames, draws once, resolves after the frame is on screen. */
  step(n: number): Promise<void>;
  act(action: DemoAction): void;
  frame(): number;
  hash(): number;
  /** Each choreographer's status, by node id. */
  statuses(): Record<string, string | undefined>;
}

declare global {
  interface Window {
    __choreo?: ChoreoTestHook;
  }
}

const CANVAS = { width: 480, height: 360 } as const;

function soloFrom(search: string): DemoSolo {
  const s = new URLSearchParams(search).get('solo') ?? 'full';
  return (DEMO_SOLOS as readonly string[]).includes(s) ? (s as DemoSolo) : 'full';
}

function marker(color: number, radius: number): THREE.Mesh {
  return new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
}

async function start(doc: Document): Promise<{ director: ChoreoDirector; draw: () => void }> {
  const canvas = doc.querySelector<HTMLCanvasElement>('#viewer');
  const status = doc.querySelector<HTMLElement>('#status');
  if (!canvas || !status) throw new Error('[choreo] choreographers.html lacks #viewer or #status');
  const viewer = createViewer(canvas, CANVAS);
  const rapier = await loadRapier();
  const skeleton = createReferenceHumanoid();
  const geometry = sitGeometry(skeleton);
  const solo = soloFrom(doc.location.search);
  const director = createChoreoDirector({
    registry: createStandardRegistry({ rapier, extra: [threeMixerType, threeCcdIkType] }),
    clips: createClipLibrary(createBuiltinClips(skeleton)),
    characterType: (solo === 'three' ? threeAdapterType : defaultType) as Parameters<typeof createChoreoDirector>[0]['characterType'],
    solo,
    seat: { back: -geometry.seatPoint[2], height: geometry.seatPoint[1] },
  });
  const c = director.character;
  const view = createSkeletonView(c.skeleton);
  viewer.scene.add(view.object);
  const gaze = marker(0xf2c94c, 0.06), reach = marker(0xd64545, 0.04);
  const chair = new THREE.Mesh(new THREE.BoxGeometry(0.45, 0.06, 0.45), new THREE.MeshStandardMaterial({ color: 0x8d6e63 }));
  chair.castShadow = true;
  viewer.scene.add(gaze, reach, chair);
  const showGaze = director.solo === 'full' || director.solo === 'three' || director.solo === 'gaze';
  const showReach = director.solo === 'full' || director.solo === 'three' || director.solo === 'reach';
  const draw = (): void => {
    view.update(c.worldT, c.worldR);
    view.object.position.set(c.root.position[0], c.root.position[1], c.root.position[2]);
    view.object.rotation.set(0, c.root.heading, 0);
    gaze.visible = showGaze;
    gaze.position.set(director.gazeTarget[0], director.gazeTarget[1], director.gazeTarget[2]);
    reach.visible = showReach;
    reach.position.set(director.reachTarget[0], director.reachTarget[1], director.reachTarget[2]);
    const seat = director.seat;
    chair.visible = seat !== null;
    if (seat !== null) {
      chair.position.set(seat[0], seat[1] - 0.03, seat[2]);
      chair.rotation.set(0, c.root.heading, 0);
    }
    viewer.frame(c.root.position[0], c.root.position[2]);
    viewer.render();
    status.textContent = `${director.solo}: ${c.coordinator.choreographerIds().map((id) => `${id} ${c.coordinator.status(id) ?? ''}`).join(', ')}`;
  };
  for (const button of doc.querySelectorAll<HTMLButtonElement>('button[data-action]')) {
    button.addEventListener('click', () => director.act(button.dataset.action as DemoAction));
  }
  draw();
  return { director, draw };
}

function run(doc: Document): void {
  const testing = new URLSearchParams(doc.location.search).has('test');
  const started = start(doc);
  if (testing) {
    let d: ChoreoDirector | null = null, drawFn: () => void = () => {};
    const nextFrame = (): Promise<void> => new Promise((r) => requestAnimationFrame(() => r()));
    window.__choreo = {
      ready: started.then((s) => { d = s.director; drawFn = s.draw; }),
      async step(n) { d?.step(n); drawFn(); await nextFrame(); },
      act: (a) => d?.act(a),
      frame: () => d?.world.frame ?? 0,
      hash: () => d?.world.poseHash() ?? 0,
      statuses: () => Object.fromEntries((d?.character.coordinator.choreographerIds() ?? []).map((id) => [id, d?.character.coordinator.status(id)])),
    };
    return;
  }
  void started.then(({ director, draw }) => {
    const loop = createFixedStepLoop({ rate: 60, maxStepsPerTick: 4 });
    const tick = (nowMs: number): void => {
      const n = loop.tick(nowMs / 1000);
      if (n > 0) director.step(n);
      loop.advance(n);
      draw();
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

run(document);
