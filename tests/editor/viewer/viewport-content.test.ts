import * as THREE from 'three';
import type { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { jointWorldPlacement, resolveJoint } from '../../../src/behavior/props/index.ts';
import { choreographerColor } from '../../../src/editor/viewer/choreographer-colors.ts';
import { viewerDemoScene } from '../../../src/editor/viewer/demo-scene.ts';
import { DEFAULT_OVERLAYS, type OverlayState } from '../../../src/editor/viewer/overlay.ts';
import { createViewportContent, type ViewportContent } from '../../../src/editor/viewer/viewport-content.ts';
import type { SceneDocument, SceneSimulation } from '../../../src/runtime/scene/index.ts';
import { exampleScene, runScene } from './fixtures.ts';

const camera = new THREE.PerspectiveCamera(45, 4 / 3, 0.1, 200);
const only = (on: Partial<OverlayState>): OverlayState => ({ ...DEFAULT_OVERLAYS, held: false, speech: false, ...on });
/** The segment endpoints a wide line draws, and how many segments. */
const segments = (l: THREE.Object3D) => {
  const g = (l as LineSegments2).geometry;
  const start = g.getAttribute('instanceStart') as THREE.InterleavedBufferAttribute;
  return { count: g.instanceCount, at: (k: number, end = 0) => new THREE.Vector3().fromArray(start.data.array as Float32Array, 6 * k + 3 * end) };
};
const children = (c: ViewportContent, name: 'shadows' | 'paths' | 'held' | 'triggers' | 'navmesh' | 'contributions') => c.overlays[name]!.object.children;

describe('the viewport content of the viewer demo scene (Node, no WebGL)', () => {
  let sim: SceneSimulation, doc: SceneDocument, content: ViewportContent;
  beforeAll(async () => {
    ({ sim, doc } = await runScene(viewerDemoScene(exampleScene('conversation'))));
    content = createViewportContent({ sim, doc });
    sim.step(60);
    content.update(camera, 480, 360);
  });
  afterAll(() => { content.dispose(); sim.dispose(); });

  it('draws each character at its root and heading, with its pick capsule there', () => {
    for (const e of content.characters.entries) {
      const p = e.character.root.position;
      expect(e.view.object.position.toArray()).toEqual([p[0], p[1], p[2]]);
      expect(e.view.object.rotation.y).toBeCloseTo(e.character.root.heading, 9);
      expect(e.proxy.base.toArray()).toEqual([p[0], p[1], p[2]]);
      expect(e.height).toBeGreaterThan(1.6);
    }
    expect(content.proxies.map((p) => `${p.target.kind}:${p.target.id}`)).toEqual(['character:ann', 'character:bob', 'smartObject:phone', 'prop:cup']);
  });

  it('puts a held phone in its holder\'s right hand and a prop at the joint it is attached to, turned with it', () => {
    const bob = sim.world.character('bob')!, ann = sim.world.character('ann')!;
    const phone = content.objects.find('smartObject', 'phone')!;
    expect(phone.holder).toBe('bob');
    const hand = new Float64Array(7);
    jointWorldPlacement(bob, resolveJoint(bob, 'rightHand'), [0, 0, 0], hand);
    expect(phone.object.position.distanceTo(new THREE.Vector3(hand[0], hand[1], hand[2]))).toBeLessThan(0.1);
    expect(phone.object.position.y).toBeGreaterThan(0.5);
    const cup = content.objects.find('prop', 'cup')!;
    const prop = sim.props.prop('cup')!;
    expect(cup.holder).toBe('ann');
    expect(cup.object.position.toArray()).toEqual(prop.position);
    expect(cup.object.quaternion.toArray()).toEqual(prop.rotation);
    jointWorldPlacement(ann, resolveJoint(ann, 'leftHand'), [0, 0, 0], hand);
    expect(cup.object.position.distanceTo(new THREE.Vector3(hand[0], hand[1], hand[2]))).toBeLessThan(0.1);
    // the pick box goes with it
    expect(cup.proxy.box.containsPoint(cup.object.position)).toBe(true);
  });

  it('held overlay: a line from each holding hand to what it holds, and a cube around it', () => {
    content.setOverlays(only({ held: true }));
    content.update(camera, 480, 360);
    const lines = segments(children(content, 'held')[0]);
    expect(lines.count).toBe(2 * 13);
    const hand = new THREE.Vector3(), phone = content.objects.find('smartObject', 'phone')!;
    expect(content.objects.holdingHand(content.objects.entries.indexOf(phone), hand)).toBe(true);
    expect(lines.at(0).distanceTo(hand)).toBeLessThan(1e-5);
    expect(lines.at(0, 1).distanceTo(phone.object.position)).toBeLessThan(1e-5);
  });

  it('shadows overlay: a ghost per choreographer of the selected character only, bypassed ones and idle transformers hidden', () => {
    content.setOverlays(only({ shadows: true }));
    content.setSelection({ kind: 'character', id: 'ann' });
    content.update(camera, 480, 360);
    const groups = children(content, 'shadows') as THREE.Group[];
    expect(groups.map((g) => g.visible)).toEqual([true, false]);
    const ann = sim.world.character('ann')!;
    const ids = ann.coordinator.choreographerIds();
    expect(groups[0].children.map((g) => g.name)).toEqual(ids.map((id) => `ghost-${id}`));
    const hidden = (id: string) => ann.coordinator.isBypassed(id) || id === 'ragdoll';
    expect(ann.coordinator.status('ragdoll')).toBe('idle');
    expect(ann.coordinator.isBypassed('ragdoll')).toBe(false);
    expect(ids.filter((id) => ann.coordinator.isBypassed(id)).length).toBeGreaterThan(0);
    expect(ids.filter(hidden).length).toBeLessThan(ids.length);
    groups[0].children.forEach((g, k) => {
      expect(g.visible).toBe(!hidden(ids[k]));
      const [lines, dots] = g.children as [LineSegments2, THREE.Points];
      expect(lines.material.color.getHex()).toBe(choreographerColor(ids[k]));
      expect((dots.material as THREE.PointsMaterial).color.getHex()).toBe(choreographerColor(ids[k]));
    });
    const locomotion = segments(groups[0].children[ids.indexOf('locomotion')].children[0]);
    expect(locomotion.count).toBeGreaterThan(20);
    // the first bone hangs from the hips, about a metre above ann's root
    const hips = locomotion.at(0);
    expect(Math.hypot(hips.x - ann.root.position[0], hips.z - ann.root.position[2])).toBeLessThan(0.15);
    expect(hips.y).toBeGreaterThan(0.7);
    content.setSelection(null);
    content.update(camera, 480, 360);
    expect(groups.map((g) => g.visible)).toEqual([true, true]);
  });

  it('contributions overlay: the selected character\'s bones coloured by their dominant choreographer', () => {
    content.setOverlays(only({ contributions: true }));
    content.setSelection({ kind: 'character', id: 'bob' });
    content.update(camera, 480, 360);
    const [limbs] = children(content, 'contributions') as THREE.InstancedMesh[];
    expect(limbs.count).toBeGreaterThan(20);
    const c = new THREE.Color();
    limbs.getColorAt(0, c); // the first limb hangs from the hips, which locomotion makes
    expect(c.getHex()).toBe(new THREE.Color(choreographerColor('locomotion')).getHex());
    expect(content.contributions('bob')?.length).toBe(sim.world.character('bob')!.skeleton.jointNames.length);
    expect(content.contributions('nobody')).toBeUndefined();
    content.setOverlays(only({}));
    expect(children(content, 'contributions')).toEqual([]);
  });

  it('triggers overlay: a region trigger is a box over its rectangle', () => {
    content.setOverlays(only({ triggers: true }));
    content.update(camera, 480, 360);
    const box = content.overlays.triggers!.object.getObjectByName('trigger-corner')!;
    expect(box.position.toArray()).toEqual([3, 1, -2.25]);
    expect(new THREE.Box3().setFromObject(box).getSize(new THREE.Vector3()).toArray()).toEqual([2, 2, 1.5]);
  });

  it('navmesh overlay: the navigator\'s walkable triangles', () => {
    content.setOverlays(only({ navmesh: true }));
    content.update(camera, 480, 360);
    const mesh = children(content, 'navmesh').find((o): o is THREE.Mesh => o instanceof THREE.Mesh)!;
    expect(mesh.geometry.index!.count).toBe(sim.world.navigation!.navigator!.debugMesh().indices.length);
    expect(mesh.geometry.index!.count).toBeGreaterThan(0);
  });

  it('draws a dragged character where the pointer has it, and back at its root afterwards', () => {
    const ann = content.characters.byId('ann')!;
    content.setDragged({ kind: 'character', id: 'ann' }, 5, -4);
    content.update(camera, 480, 360);
    expect([ann.view.object.position.x, ann.view.object.position.z]).toEqual([5, -4]);
    expect(ann.proxy.base.x).toBe(5);
    content.setDragged(null);
    content.update(camera, 480, 360);
    expect(ann.view.object.position.x).toBe(ann.character.root.position[0]);
  });

  it('highlights the selection: a ring under a character, a box around an object', () => {
    const marker = content.root.getObjectByName('selection-marker')!;
    const [ring, box] = marker.children;
    content.setSelection({ kind: 'character', id: 'bob' });
    content.update(camera, 480, 360);
    expect([ring.visible, box.visible]).toEqual([true, false]);
    expect(ring.position.x).toBeCloseTo(sim.world.character('bob')!.root.position[0], 6);
    content.setSelection({ kind: 'prop', id: 'cup' });
    content.update(camera, 480, 360);
    expect([ring.visible, box.visible]).toEqual([false, true]);
    content.setSelection({ kind: 'prop', id: 'no-such-prop' });
    content.update(camera, 480, 360);
    expect([ring.visible, box.visible]).toEqual([false, false]);
  });
});

describe('the paths overlay in the plaza', () => {
  it('draws each walking agent\'s path from where it is, and a ring at its target', async () => {
    const { sim, doc } = await runScene(exampleScene('plaza'));
    const content = createViewportContent({ sim, doc });
    content.setOverlays(only({ paths: true }));
    sim.step(120);
    content.update(camera, 480, 360);
    const [lineObject, rings] = children(content, 'paths') as [THREE.Object3D, THREE.InstancedMesh];
    const lines = segments(lineObject);
    expect(lines.count).toBeGreaterThan(0);
    expect(rings.count).toBeGreaterThan(2);
    const start = lines.at(0).sub(new THREE.Vector3(0, 0.05, 0));
    const agents = sim.world.navigation!.layer!.agents;
    let nearest = Infinity;
    for (let i = 0; i < agents.n; i++) nearest = Math.min(nearest, start.distanceTo(new THREE.Vector3(agents.pos[3 * i], agents.pos[3 * i + 1], agents.pos[3 * i + 2])));
    expect(nearest).toBeLessThan(1e-4);
    content.dispose();
    sim.dispose();
  }, 60_000);
});

describe('a frame', () => {
  it('makes no three.js objects, geometries or materials once the overlays are bound (ids come from global counters)', async () => {
    const { sim, doc } = await runScene(viewerDemoScene(exampleScene('conversation')));
    const content = createViewportContent({ sim, doc });
    content.setOverlays({ ...DEFAULT_OVERLAYS, shadows: true, contributions: true, navmesh: true, paths: true, triggers: true, held: true });
    content.setSelection({ kind: 'character', id: 'ann' });
    const ids = () => [new THREE.Object3D().id, new THREE.BufferGeometry().id, new THREE.MeshBasicMaterial().id];
    sim.step(200);
    content.update(camera, 480, 360); // binds what the overlays bind lazily (ghosts, sticks, the navmesh)
    const before = ids();
    for (let f = 0; f < 120; f++) { sim.step(1); content.update(camera, 480, 360); }
    expect(ids().map((id, k) => id - before[k])).toEqual([1, 1, 1]);
    content.dispose();
    sim.dispose();
  });
});

describe('dispose', () => {
  it('frees every geometry and material the content made, and leaves the scene', async () => {
    const { sim, doc } = await runScene(viewerDemoScene(exampleScene('conversation')));
    const content = createViewportContent({ sim, doc });
    const scene = new THREE.Scene();
    scene.add(content.root);
    content.setOverlays({ ...DEFAULT_OVERLAYS, shadows: true, contributions: true, navmesh: true, paths: true, triggers: true, held: true });
    content.setSelection({ kind: 'character', id: 'ann' });
    sim.step(10);
    content.update(camera, 480, 360);
    const live = new Set<object>();
    content.root.traverse((o) => {
      const m = o as THREE.Mesh;
      for (const r of [m.geometry, ...(Array.isArray(m.material) ? m.material : [m.material])]) {
        if (r === undefined || live.has(r)) continue;
        live.add(r);
        r.addEventListener('dispose', () => live.delete(r));
      }
    });
    expect(live.size).toBeGreaterThan(20);
    content.dispose();
    expect(live.size).toBe(0);
    expect(scene.children).toEqual([]);
    sim.dispose();
  });
});
