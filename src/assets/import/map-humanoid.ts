/**
 * Bone mapping onto the canonical (VRM 1.0) humanoid: the file's declared map first, then
 * joint names, then the skeleton's shape. Every pick is checked by topology: the hips must be
 * an ancestor of both upper legs and of the spine, the spine chain runs hips -> spine ->
 * chest -> upperChest -> neck -> head, each limb runs upper -> lower -> hand/foot, and a
 * name match that breaks this is rejected (with a diagnostic) and the next candidate, or
 * the shape, is used. One exception: a foot outside its leg chain (an IK target, as in
 * RobotExpressive) is accepted when it sits where the ankle should be.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { isHumanoidBoneName, type HumanoidBoneName, type SkeletonDef } from '../../core/skeleton/index.ts';
import type { BoneIndices } from './body-frame.ts';
import { buildNameCandidates, FINGER_KINDS, type NameCandidates } from './map-candidates.ts';
import { composeMapping } from './mapping-result.ts';
import { commonAncestor, createRig, dist, isAncestor, type Rig } from './rig.ts';
import { guessTopology, type TopologyGuess } from './topology.ts';
import type { HumanoidMapping, MappingMethod } from './types.ts';

/** Working state of one mapping run. */
interface MapState {
  readonly rig: Rig;
  readonly names: NameCandidates;
  readonly shape: TopologyGuess;
  readonly bones: BoneIndices;
  readonly method: Partial<Record<HumanoidBoneName, MappingMethod>>;
  readonly used: Set<number>;
  readonly diagnostics: Diagnostic[];
  rejected: number;
}

/** null when joint j may be `bone`, else the reason it may not. */
type Check = (j: number) => string | null;

function assign(st: MapState, bone: HumanoidBoneName, j: number, method: MappingMethod): void {
  st.bones[bone] = j;
  st.method[bone] = method;
  st.used.add(j);
}

function reject(st: MapState, bone: HumanoidBoneName, j: number, reason: string): void {
  st.rejected++;
  const name = st.rig.names[j];
  st.diagnostics.push(diagnostic('import/name-rejected', ['joints', name], `"${name}" is named like ${bone} but ${reason}; it is not mapped to ${bone}.`));
}

/**
 * Named candidates first, then the shape's guess; the first that passes `check` wins. A named
 * candidate that fails `check` but passes `rescue` is taken anyway, with `rescued` reporting it.
 */
function pick(st: MapState, bone: HumanoidBoneName, check: Check, rescue?: (j: number) => boolean, rescued?: (j: number) => Diagnostic): void {
  if (st.bones[bone] !== undefined) return;
  for (const j of st.names.bones.get(bone) ?? []) {
    if (st.used.has(j)) continue;
    const why = check(j);
    if (why === null) { assign(st, bone, j, 'name'); return; }
    if (rescue && rescued && rescue(j)) { assign(st, bone, j, 'name'); st.diagnostics.push(rescued(j)); return; }
    reject(st, bone, j, why);
  }
  const t = st.shape.bones[bone];
  if (t !== undefined && !st.used.has(t) && check(t) === null) assign(st, bone, t, 'topology');
}

/** The bone's joint if mapped, else its best name candidate, else the shape's guess. */
function tentative(st: MapState, bone: HumanoidBoneName): number | undefined {
  return st.bones[bone] ?? st.names.bones.get(bone)?.[0] ?? st.shape.bones[bone];
}

const below = (st: MapState, a: number | undefined, j: number, what: string): string | null =>
  a === undefined || isAncestor(st.rig, a, j) ? null : `is not below ${what} "${st.rig.names[a]}"`;
const notIn = (st: MapState, a: number | undefined, j: number, what: string): string | null =>
  a !== undefined && (a === j || isAncestor(st.rig, a, j)) ? `lies inside the ${what} "${st.rig.names[a]}"` : null;

function firstReason(...reasons: (string | null)[]): string | null {
  for (const r of reasons) if (r !== null) return r;
  return null;
}

function mapDeclared(st: MapState, declared: Record<string, string>): void {
  for (const [bone, joint] of Object.entries(declared)) {
    const j = st.rig.names.indexOf(joint);
    if (!isHumanoidBoneName(bone) || j < 0 || st.used.has(j) || st.bones[bone] !== undefined) continue;
    assign(st, bone, j, 'declared');
  }
}

function mapHips(st: MapState): void {
  if (st.bones.hips !== undefined) return;
  const required = [tentative(st, 'leftUpperLeg'), tentative(st, 'rightUpperLeg'), tentative(st, 'neck') ?? tentative(st, 'head') ?? st.shape.bones.spine]
    .filter((j): j is number => j !== undefined);
  const check: Check = (h) => {
    for (const r of required) if (!isAncestor(st.rig, h, r)) return `is not an ancestor of "${st.rig.names[r]}" (the hips must hold both legs and the spine)`;
    return null;
  };
  for (const j of st.names.bones.get('hips') ?? []) {
    if (check(j) === null) { assign(st, 'hips', j, 'name'); return; }
    reject(st, 'hips', j, check(j) as string);
  }
  if (required.length >= 2) {
    const a = commonAncestor(st.rig, required);
    if (a >= 0 && !required.includes(a) && !st.used.has(a)) { assign(st, 'hips', a, 'topology'); return; }
  }
  const t = st.shape.bones.hips;
  if (t !== undefined && check(t) === null) assign(st, 'hips', t, 'topology');
}

function mapNeckHead(st: MapState): void {
  const legs = (j: number): string | null => firstReason(notIn(st, tentative(st, 'leftUpperLeg'), j, 'leg'), notIn(st, tentative(st, 'rightUpperLeg'), j, 'leg'));
  pick(st, 'neck', (j) => firstReason(below(st, st.bones.hips, j, 'the hips'), legs(j)));
  pick(st, 'head', (j) => firstReason(below(st, st.bones.neck ?? st.bones.hips, j, st.bones.neck !== undefined ? 'the neck' : 'the hips'), legs(j)));
}

/** spine, chest, upperChest along the path from the hips to the neck (see the file comment). */
function mapTorso(st: MapState): void {
  const { rig, bones } = st;
  const slots = ['spine', 'chest', 'upperChest'] as const;
  const hips = bones.hips;
  let top = bones.neck ?? bones.head;
  let includeTop = false;
  if (top === undefined) {
    const arms = [tentative(st, 'leftUpperArm'), tentative(st, 'rightUpperArm')].filter((j): j is number => j !== undefined);
    if (arms.length > 0) { top = commonAncestor(rig, arms); includeTop = true; }
  }
  if (hips === undefined || top === undefined || top < 0 || !isAncestor(rig, hips, top)) {
    for (const s of slots) pick(st, s, (j) => below(st, hips, j, 'the hips'));
    return;
  }
  const path: number[] = [];
  for (let p = includeTop ? top : rig.parents[top]; p >= 0 && p !== hips; p = rig.parents[p]) path.unshift(p);
  const at = new Map<string, number>(); // slot -> index in path
  for (const s of slots) {
    const j = bones[s];
    if (j !== undefined) { const k = path.indexOf(j); if (k >= 0) at.set(s, k); }
  }
  // Anchor names (chest, abdomen, torso) pin a slot unless several joints claim it.
  const claims = new Map<string, number[]>();
  path.forEach((j, k) => {
    const p = st.names.parsed[j];
    if (p.torso === 'anchor' && !st.used.has(j)) claims.set(p.kind as string, [...(claims.get(p.kind as string) ?? []), k]);
  });
  let last = -1;
  for (const s of slots) {
    if (at.has(s)) { last = at.get(s) as number; continue; }
    const ks = claims.get(s);
    if (bones[s] === undefined && ks && ks.length === 1 && ks[0] > last) {
      assign(st, s, path[ks[0]], 'name');
      at.set(s, ks[0]);
      last = ks[0];
    }
  }
  // Runs of empty slots take the free joints between their neighbours, spread evenly.
  let k = 0;
  while (k < slots.length) {
    if (bones[slots[k]] !== undefined) { k++; continue; }
    let e = k;
    while (e < slots.length && bones[slots[e]] === undefined) e++;
    const lo = k > 0 ? (at.get(slots[k - 1]) ?? -1) + 1 : 0;
    const hi = e < slots.length ? (at.get(slots[e]) ?? path.length) : path.length;
    const m = e - k;
    const open = path.slice(Math.max(lo, 0), hi).filter((j) => !st.used.has(j));
    // joints with torso names first (a rejected "Hips" between hips and spine is no spine)
    const named = open.filter((j) => st.names.parsed[j].torso !== null);
    const free = named.length >= m ? named : open;
    for (let i = 0; i < Math.min(m, free.length); i++) {
      const idx = free.length > m && m > 1 ? Math.round((i * (free.length - 1)) / (m - 1)) : i;
      const j = free[Math.min(idx, free.length - 1)];
      if (st.used.has(j)) continue;
      assign(st, slots[k + i], j, st.names.parsed[j].torso === 'ordinal' ? 'name' : 'topology');
      at.set(slots[k + i], path.indexOf(j));
    }
    k = e;
  }
}

/**
 * Whether an out-of-chain foot (an IK target) sits where its leg ends: farther from the hip
 * than the knee (1.3 to 3.5 thighs) and within 40 degrees of the thigh's line.
 */
function ikFootFits(st: MapState, upper: number | undefined, lower: number | undefined, j: number): boolean {
  if (upper === undefined || lower === undefined) return false;
  const w = st.rig.w;
  const thigh = dist(w, upper, lower), reach = dist(w, upper, j);
  if (!(thigh > 0) || reach < 1.3 * thigh || reach > 3.5 * thigh) return false;
  let d = 0;
  for (let k = 0; k < 3; k++) d += (w[3 * lower + k] - w[3 * upper + k]) * (w[3 * j + k] - w[3 * upper + k]);
  return d / (thigh * reach) >= Math.cos((40 * Math.PI) / 180);
}

function mapLeg(st: MapState, side: 'left' | 'right'): void {
  const b = (s: string): HumanoidBoneName => `${side}${s}` as HumanoidBoneName;
  const other = side === 'left' ? 'rightUpperLeg' : 'leftUpperLeg';
  const torsoTop = st.bones.chest ?? st.bones.upperChest ?? st.bones.neck;
  pick(st, b('UpperLeg'), (j) => firstReason(below(st, st.bones.hips, j, 'the hips'), notIn(st, torsoTop, j, 'upper body'), notIn(st, st.bones[other], j, 'other leg')));
  const upper = st.bones[b('UpperLeg')];
  pick(st, b('LowerLeg'), (j) => below(st, upper, j, 'the upper leg'));
  const lower = st.bones[b('LowerLeg')];
  pick(st, b('Foot'), (j) => below(st, lower, j, 'the lower leg'),
    (j) => ikFootFits(st, upper, lower, j) && notIn(st, st.bones.hips, j, 'hips') === null,
    (j) => diagnostic('import/foot-outside-chain', ['joints', st.rig.names[j]], `"${st.rig.names[j]}" is not below "${st.rig.names[lower as number]}" (an IK target?) but sits where that leg ends; mapped as ${b('Foot')}.`));
  pick(st, b('Toes'), (j) => below(st, st.bones[b('Foot')], j, 'the foot'));
}

function mapArm(st: MapState, side: 'left' | 'right'): void {
  const b = (s: string): HumanoidBoneName => `${side}${s}` as HumanoidBoneName;
  const legs = (j: number): string | null => firstReason(notIn(st, st.bones.leftUpperLeg, j, 'leg'), notIn(st, st.bones.rightUpperLeg, j, 'leg'));
  const torso = st.bones.spine ?? st.bones.hips;
  const other = side === 'left' ? 'rightUpperArm' : 'leftUpperArm';
  pick(st, b('UpperArm'), (j) => firstReason(below(st, torso, j, 'the spine'), legs(j), notIn(st, st.bones.neck ?? st.bones.head, j, 'neck'), notIn(st, st.bones[other], j, 'other arm')));
  const upper = st.bones[b('UpperArm')];
  pick(st, b('Shoulder'), (j) => firstReason(upper !== undefined && isAncestor(st.rig, j, upper) ? null : 'is not above the upper arm', below(st, torso, j, 'the spine')));
  pick(st, b('LowerArm'), (j) => below(st, upper, j, 'the upper arm'));
  pick(st, b('Hand'), (j) => below(st, st.bones[b('LowerArm')], j, 'the lower arm'));
}

function mapFingers(st: MapState, side: 'left' | 'right'): void {
  const root = st.bones[`${side}LowerArm`] ?? st.bones[`${side}Hand`];
  if (root === undefined) return;
  for (const finger of FINGER_KINDS) {
    const cap = finger.charAt(0).toUpperCase() + finger.slice(1);
    const segs = finger === 'thumb' ? ['Metacarpal', 'Proximal', 'Distal'] : ['Proximal', 'Intermediate', 'Distal'];
    const bonesOf = segs.map((s) => `${side}${cap}${s}` as HumanoidBoneName);
    for (const bone of bonesOf) pick(st, bone, (j) => below(st, root, j, 'the arm')); // canonical names
    if (bonesOf.some((bone) => st.bones[bone] !== undefined)) continue;
    let prev = -1, k = 0;
    for (const j of st.names.fingers.get(`${side}:${finger}`) ?? []) {
      if (k >= 3 || st.used.has(j) || !isAncestor(st.rig, root, j)) continue;
      if (prev >= 0 && !isAncestor(st.rig, prev, j)) continue;
      assign(st, bonesOf[k++], j, 'name');
      prev = j;
    }
  }
}

/**
 * Maps a skeleton onto the canonical humanoid. `declared` (bone name -> joint name, e.g.
 * from a VRM file) is taken as given where its joints exist. Bind-time: allocates.
 */
export function mapHumanoid(skeleton: SkeletonDef, declared?: Readonly<Record<string, string>>): HumanoidMapping {
  const rig = createRig(skeleton);
  const shape = guessTopology(rig);
  const names = buildNameCandidates(rig, shape.bones);
  const st: MapState = { rig, names, shape, bones: {}, method: {}, used: new Set(), diagnostics: [], rejected: 0 };
  if (declared) mapDeclared(st, { ...declared });
  mapHips(st);
  mapNeckHead(st);
  mapTorso(st);
  for (const side of ['left', 'right'] as const) mapLeg(st, side);
  for (const side of ['left', 'right'] as const) mapArm(st, side);
  for (const side of ['left', 'right'] as const) mapFingers(st, side);
  for (const side of ['left', 'right'] as const) pick(st, `${side}Eye`, (j) => below(st, st.bones.head, j, 'the head'));
  pick(st, 'jaw', (j) => below(st, st.bones.head, j, 'the head'));
  return composeMapping(rig, st.bones, st.method, st.diagnostics, st.rejected, declared !== undefined && Object.keys(declared).length > 0);
}
