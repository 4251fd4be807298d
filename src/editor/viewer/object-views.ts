/**
 * The scene's objects as the simulation has them: smart objects (seats as boxes, as the
 * runtime's scene view draws them; a handheld one, a phone, as a small box), props and
 * thrown balls, each with a pick box that follows it. Held things follow the hand that holds
 * them, with the hand's rotation: a prop attached to a joint is where the prop world put it
 * (root, heading, joint transform and offset), and a smart object with a holder (a phone
 * handed over) is in its holder's right hand, the hand the phone clips use.
 */
import * as THREE from 'three';
import { jointWorldPlacement, resolveJoint } from '../../behavior/props/index.ts';
import type { WorldCharacter } from '../../core/world/index.ts';
import { createBallMesh, createPropMesh, createSeatMeshes, disposeMeshes } from '../../runtime/embed/scene-props-view.ts';
import type { SceneDocument, SceneSimulation } from '../../runtime/scene/index.ts';
import { boxProxy, type BoxProxy } from './pick-proxies.ts';

/** The joint a smart object's holder holds it with. */
export const HELD_JOINT = 'rightHand';
/** How far from the hand joint, toward the fingers, a held object sits (metres). */
const GRIP_DISTANCE = 0.07;
/** Half the side of a small object's pick box (metres). */
const SMALL_PICK_HALF = 0.12;
/** Margin around a seat object's boxes (metres). */
const SEAT_PICK_MARGIN = 0.05;

/** A smart object or prop as drawn. */
export interface ObjectEntry {
  readonly kind: 'smartObject' | 'prop';
  readonly id: string;
  /** Index in the document's list of its kind. */
  readonly index: number;
  /** A seat object's group of boxes, or a small object's mesh. */
  readonly object: THREE.Object3D;
  readonly proxy: BoxProxy;
  /** True for phones and props: one small box, which a character may hold. */
  readonly isSmall: boolean;
  /** Who holds it now (a character id), or null; kept current by update(). */
  holder: string | null;
  /** The holder's joint that holds it (-1: none), and that joint's name as the prop names it. */
  holdJoint: number;
  holdJointName: string;
}

/** Where a character's hand holds things: a joint and an offset in its frame. */
interface Grip {
  readonly character: WorldCharacter;
  readonly joint: number;
  readonly offset: readonly number[];
}

/** The objects' views. */
export interface ObjectViews {
  readonly entries: readonly ObjectEntry[];
  find(kind: 'smartObject' | 'prop', id: string): ObjectEntry | undefined;
  /** Draws entry `index` moved to (x, z) (a seat object: its position) until cleared with -1. */
  setDragged(index: number, x: number, z: number): void;
  /** World position of the hand that holds entry `index`, into out; false when nobody holds it. Allocates: no. */
  holdingHand(index: number, out: THREE.Vector3): boolean;
  /** Places everything where the simulation has it. Allocates: no. */
  update(): void;
  dispose(): void;
}

/** A smart object drawn as one small box, not seats: a phone, or anything a character holds. */
export function isHandheld(o: SceneDocument['smartObjects'][number]): boolean {
  return o.holder !== null || o.kind === 'phone';
}

/** The grip of each character: its right hand (or its first joint), offset toward the hand's first child. */
function gripsOf(characters: readonly WorldCharacter[]): Map<string, Grip> {
  const out = new Map<string, Grip>();
  for (const c of characters) {
    const joint = Math.max(0, resolveJoint(c, HELD_JOINT));
    const child = c.skeleton.parents.indexOf(joint);
    let offset: readonly number[] = [0, 0, 0];
    if (child > joint) {
      const x = c.skeleton.restT[3 * child], y = c.skeleton.restT[3 * child + 1], z = c.skeleton.restT[3 * child + 2];
      const len = Math.sqrt(x * x + y * y + z * z);
      if (len > 1e-6) offset = [(x / len) * GRIP_DISTANCE, (y / len) * GRIP_DISTANCE, (z / len) * GRIP_DISTANCE];
    }
    out.set(c.id, { character: c, joint, offset });
  }
  return out;
}

/** Builds the views of the document's smart objects, props and throws under `parent`. Bind-time: allocates. */
export function createObjectViews(doc: SceneDocument, sim: SceneSimulation, parent: THREE.Object3D): ObjectViews {
  const meshes: THREE.Mesh[] = [];
  const entries: ObjectEntry[] = [];
  const small = (mesh: THREE.Mesh, kind: ObjectEntry['kind'], id: string, index: number, at: readonly number[]): ObjectEntry => {
    mesh.visible = true;
    mesh.position.set(at[0], at[1], at[2]);
    meshes.push(mesh);
    parent.add(mesh);
    const h = SMALL_PICK_HALF;
    return { kind, id, index, object: mesh, proxy: boxProxy({ kind, id }, [at[0] - h, at[1] - h, at[2] - h], [at[0] + h, at[1] + h, at[2] + h]), isSmall: true, holder: null, holdJoint: -1, holdJointName: '' };
  };
  /** Each seat object's pick box where its document puts it (a dragged one's moves from there). */
  const seatBoxes: THREE.Box3[] = [];
  doc.smartObjects.forEach((o, index) => {
    if (isHandheld(o)) { entries.push(small(createPropMesh('phone'), 'smartObject', o.id, index, o.position)); seatBoxes.push(new THREE.Box3()); return; }
    const group = new THREE.Group();
    const seats = createSeatMeshes(o);
    for (const m of seats) { group.add(m); meshes.push(m); }
    parent.add(group);
    const box = new THREE.Box3().setFromObject(group).expandByScalar(SEAT_PICK_MARGIN);
    seatBoxes.push(box);
    entries.push({ kind: 'smartObject', id: o.id, index, object: group, proxy: boxProxy({ kind: 'smartObject', id: o.id }, box.min.toArray(), box.max.toArray()), isSmall: false, holder: null, holdJoint: -1, holdJointName: '' });
  });
  const firstProp = entries.length;
  doc.props.forEach((p, index) => entries.push(small(createPropMesh(p.kind), 'prop', p.id, index, p.position)));
  const balls = doc.throws.map((t) => { const m = createBallMesh(t.ball.radius); meshes.push(m); parent.add(m); return { id: t.ball.id, mesh: m }; });
  const grips = gripsOf(sim.world.characters);
  const byKey = new Map(entries.map((e) => [`${e.kind}:${e.id}`, e] as const));
  const place = new Float64Array(7);
  const docObjects = doc.smartObjects;
  let dragged = -1, dragX = 0, dragZ = 0;

  /** Puts a small entry's mesh at `place` (position then rotation) and its pick box around it. */
  const putSmall = (e: ObjectEntry, withRotation: boolean): void => {
    const m = e.object;
    m.position.set(place[0], place[1], place[2]);
    if (withRotation) m.quaternion.set(place[3], place[4], place[5], place[6]);
    const h = SMALL_PICK_HALF;
    e.proxy.box.min.set(place[0] - h, place[1] - h, place[2] - h);
    e.proxy.box.max.set(place[0] + h, place[1] + h, place[2] + h);
  };
  const updateSmartObject = (e: ObjectEntry, i: number): void => {
    const o = docObjects[e.index];
    if (!e.isSmall) {
      const dx = i === dragged ? dragX - o.position[0] : 0, dz = i === dragged ? dragZ - o.position[2] : 0;
      e.object.position.set(dx, 0, dz);
      e.proxy.box.copy(seatBoxes[e.index]);
      e.proxy.box.min.x += dx; e.proxy.box.max.x += dx; e.proxy.box.min.z += dz; e.proxy.box.max.z += dz;
      return;
    }
    e.holder = sim.stage.objects.holder(e.id);
    const grip = e.holder === null ? undefined : grips.get(e.holder);
    e.holdJoint = grip === undefined ? -1 : grip.joint;
    if (grip !== undefined) {
      jointWorldPlacement(grip.character, grip.joint, grip.offset, place);
      putSmall(e, true);
      return;
    }
    place[0] = i === dragged ? dragX : o.position[0]; place[1] = o.position[1]; place[2] = i === dragged ? dragZ : o.position[2];
    e.object.rotation.set(0, o.heading, 0);
    putSmall(e, false);
  };
  const updateProp = (e: ObjectEntry, i: number): void => {
    const p = sim.props.props[e.index];
    if (p === undefined) return;
    const a = p.attachedTo, before = e.holder;
    e.holder = a === undefined ? null : a.actor;
    if (a === undefined) e.holdJoint = -1;
    else if (a.joint !== e.holdJointName || a.actor !== before || e.holdJoint < 0) {
      // a name lookup only when the attachment changes, not every frame
      const grip = grips.get(a.actor);
      e.holdJointName = a.joint;
      e.holdJoint = grip === undefined ? -1 : resolveJoint(grip.character, a.joint);
    }
    const free = i === dragged && e.holder === null;
    place[0] = free ? dragX : p.position[0]; place[1] = p.position[1]; place[2] = free ? dragZ : p.position[2];
    const r = p.rotation;
    if (r !== undefined) { place[3] = r[0]; place[4] = r[1]; place[5] = r[2]; place[6] = r[3]; } else e.object.rotation.set(0, p.heading, 0);
    putSmall(e, r !== undefined);
  };

  return {
    entries,
    find: (kind, id) => byKey.get(`${kind}:${id}`),
    setDragged(index, x, z) { dragged = index; dragX = x; dragZ = z; },
    holdingHand(index, out) {
      const e = entries[index];
      const grip = e === undefined || e.holder === null ? undefined : grips.get(e.holder);
      if (grip === undefined || e.holdJoint < 0) return false;
      const c = grip.character, j = e.holdJoint, h = c.root.heading, cs = Math.cos(h), sn = Math.sin(h);
      const x = c.worldT[3 * j], y = c.worldT[3 * j + 1], z = c.worldT[3 * j + 2];
      out.set(c.root.position[0] + cs * x + sn * z, c.root.position[1] + y, c.root.position[2] - sn * x + cs * z);
      return true;
    },
    update() {
      for (let i = 0; i < entries.length; i++) {
        if (i < firstProp) updateSmartObject(entries[i], i);
        else updateProp(entries[i], i);
      }
      for (let i = 0; i < balls.length; i++) {
        const b = sim.balls.ball(balls[i].id), m = balls[i].mesh;
        m.visible = b !== undefined && (b.state === 'flying' || b.state === 'landed');
        if (b !== undefined) m.position.set(b.position[0], b.position[1], b.position[2]);
      }
    },
    dispose() {
      disposeMeshes(meshes);
      for (const e of entries) e.object.removeFromParent();
    },
  };
}
