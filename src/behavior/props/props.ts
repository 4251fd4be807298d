/**
 * Props as scene objects (issue 6): a `PropWorld` holds plain-data props (schema.ts) over a
 * world. An attached prop follows its joint: after every world step `update()` puts it at
 * root + Ry(heading) (worldT[j] + worldR[j] offset), with the world rotation
 * Ry(heading) worldR[j] and the heading as that rotation's yaw. Detaching leaves the prop
 * where it was last placed. No module state; the world is passed in.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { qFromAxisAngle, qMultiply, qRotateVec3 } from '../../core/math/index.ts';
import type { World, WorldCharacter } from '../../core/world/index.ts';
import { PropAttachmentSchema, PropSchema, type PropAttachment, type PropDef, type PropDefInput } from './schema.ts';

/** The props of one scene. */
export interface PropWorld {
  /** Props in insertion order (plain data, updated in place by `update`). */
  readonly props: readonly PropDef[];
  prop(id: string): PropDef | undefined;
  /** Adds a prop (validated; an attached one is placed at once). A duplicate id is refused. */
  add(def: PropDefInput): Diagnostic[];
  /** Attaches a prop to a joint of an actor; it is placed at once. */
  attach(id: string, attachment: { actor: string; joint: string; offset?: readonly number[] }): Diagnostic[];
  /** Detaches a prop: it stays where it was. */
  detach(id: string): Diagnostic[];
  /** Places every attached prop from its joint; call after each world step. */
  update(): void;
  /** The props as plain data (a deep copy). */
  snapshot(): PropDef[];
  restore(props: readonly PropDef[]): void;
}

/** The joint index of `name` (a joint name or a canonical humanoid bone name), or -1. */
export function resolveJoint(character: WorldCharacter, name: string): number {
  const j = character.skeleton.jointNames.indexOf(name);
  if (j >= 0) return j;
  const h = (character.skeleton.humanoid as Readonly<Record<string, number | undefined>>)[name];
  return h ?? -1;
}

const scratch = new Float64Array(12);

/**
 * The world placement of a point `offset` in joint `j`'s frame: writes position (3) then
 * rotation (4, x y z w) into `out`. Allocates: no.
 */
export function jointWorldPlacement(character: WorldCharacter, j: number, offset: readonly number[], out: Float64Array | number[]): void {
  const s = scratch;
  s[8] = offset[0]; s[9] = offset[1]; s[10] = offset[2];
  qRotateVec3(s, 0, character.worldR, 4 * j, s, 8);
  s[0] += character.worldT[3 * j]; s[1] += character.worldT[3 * j + 1]; s[2] += character.worldT[3 * j + 2];
  qFromAxisAngle(s, 4, 0, 1, 0, character.root.heading);
  qRotateVec3(s, 8, s, 4, s, 0);
  const p = character.root.position;
  out[0] = p[0] + s[8]; out[1] = p[1] + s[9]; out[2] = p[2] + s[10];
  qMultiply(s, 0, s, 4, character.worldR, 4 * j);
  out[3] = s[0]; out[4] = s[1]; out[5] = s[2]; out[6] = s[3];
}

/** The yaw (radians about +Y, 0 = +Z) of the forward axis a rotation takes +Z to. */
function yawOf(q: readonly number[]): number {
  const [x, y, z, w] = q;
  const fx = 2 * (x * z + w * y), fz = 1 - 2 * (x * x + y * y);
  return Math.atan2(fx, fz);
}

/** Builds the props of a scene over `world`. Bind-time: allocates. */
export function createPropWorld(world: World, docs: readonly PropDefInput[] = []): PropWorld {
  const props: PropDef[] = [];
  const out = new Float64Array(7);
  const find = (id: string): PropDef | undefined => props.find((p) => p.id === id);
  const unknownProp = (id: string): Diagnostic[] => [diagnostic('behavior/unknown-object', ['props', id], `no prop "${id}"`)];

  const check = (id: string, a: PropAttachment): Diagnostic[] => {
    const c = world.character(a.actor);
    if (c === undefined) return [diagnostic('behavior/unknown-actor', ['props', id, 'attachedTo', 'actor'], `no character "${a.actor}" to attach "${id}" to`)];
    if (resolveJoint(c, a.joint) < 0) return [diagnostic('behavior/bad-argument', ['props', id, 'attachedTo', 'joint'], `"${a.actor}" has no joint "${a.joint}"`)];
    return [];
  };
  const place = (p: PropDef): void => {
    const a = p.attachedTo;
    if (a === undefined) return;
    const c = world.character(a.actor);
    if (c === undefined) return;
    jointWorldPlacement(c, resolveJoint(c, a.joint), a.offset, out);
    p.position[0] = out[0]; p.position[1] = out[1]; p.position[2] = out[2];
    p.rotation = [out[3], out[4], out[5], out[6]];
    p.heading = yawOf(p.rotation);
  };

  const api: PropWorld = {
    props,
    prop: find,
    add(def) {
      const r = PropSchema.safeParse(def);
      if (!r.success) return r.error.issues.map((i) => diagnostic('behavior/schema', ['props', ...i.path.map(String)], i.message));
      if (find(r.data.id) !== undefined) return [diagnostic('behavior/schema', ['props', r.data.id], `duplicate prop id "${r.data.id}"`)];
      const problems = r.data.attachedTo !== undefined ? check(r.data.id, r.data.attachedTo) : [];
      if (problems.length > 0) return problems;
      props.push(r.data);
      place(r.data);
      return [];
    },
    attach(id, attachment) {
      const p = find(id);
      if (p === undefined) return unknownProp(id);
      const r = PropAttachmentSchema.safeParse(attachment);
      if (!r.success) return r.error.issues.map((i) => diagnostic('behavior/bad-argument', ['props', id, 'attachedTo', ...i.path.map(String)], i.message));
      const problems = check(id, r.data);
      if (problems.length > 0) return problems;
      p.attachedTo = r.data;
      place(p);
      return [];
    },
    detach(id) {
      const p = find(id);
      if (p === undefined) return unknownProp(id);
      delete p.attachedTo;
      return [];
    },
    update() { for (const p of props) place(p); },
    snapshot: () => structuredClone(props),
    restore(list) { props.length = 0; for (const p of list) props.push(structuredClone(p)); },
  };
  for (const d of docs) {
    const problems = api.add(d);
    if (problems.length > 0) throw new Error(`[props] ${problems.map((x) => x.message).join('; ')}`);
  }
  return api;
}
