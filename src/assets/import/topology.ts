/**
 * Mapping by shape, for rigs whose names say little. From the hips (the first joint, from
 * the root, with three or more child chains, else the root's first branching joint) the
 * spine runs through the child with the most joints up to the joint where two similar chains
 * (the arms) branch off; above it the neck and head. The two most similar remaining hip
 * chains are the legs. Along a limb chain the two longest consecutive segments are the upper
 * and lower limb. Left and right come from side words in the chain's names, else from the
 * rest positions and the body frame.
 */
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';
import { estimateBodyFrame, type BoneIndices } from './body-frame.ts';
import { parseBoneName } from './bone-names.ts';
import { dist, MAX_SHAPE_JOINTS, reachThrough, subtreeCentroid, type Rig } from './rig.ts';

/** A shape-based guess: bone -> joint index. */
export interface TopologyGuess {
  readonly bones: BoneIndices;
  /** The arm and leg chains found, by side (joint indices from the chain's root). */
  readonly arms: { readonly left: readonly number[]; readonly right: readonly number[] };
  readonly legs: { readonly left: readonly number[]; readonly right: readonly number[] };
}

/** A child chain counts when it has two joints or more and reaches 10% of the rig's size. */
function substantialKids(rig: Rig, j: number): number[] {
  const thr = 0.1 * rig.size;
  return rig.children[j].filter((c) => rig.count[c] >= 2 && reachThrough(rig, j, c) >= thr);
}

/** The two most alike chains (reach and joint count) among `kids` from joint j, or null. */
function similarPair(rig: Rig, j: number, kids: readonly number[]): [number, number] | null {
  let best: [number, number] | null = null;
  let bestScore = -Infinity;
  for (let a = 0; a < kids.length; a++) {
    for (let b = a + 1; b < kids.length; b++) {
      const ra = reachThrough(rig, j, kids[a]), rb = reachThrough(rig, j, kids[b]);
      const sim = Math.min(ra, rb) / Math.max(ra, rb, 1e-12);
      const score = sim - 0.05 * Math.abs(rig.count[kids[a]] - rig.count[kids[b]]) + 0.01 * Math.min(ra, rb) / (rig.size || 1);
      if (score > bestScore) { bestScore = score; best = [kids[a], kids[b]]; }
    }
  }
  return best;
}

/** The hips by shape, or -1. */
export function findHips(rig: Rig): number {
  for (let j = 0; j < rig.n; j++) if (substantialKids(rig, j).length >= 3) return j;
  // else the first branching joint below the largest root
  let root = -1;
  for (let j = 0; j < rig.n; j++) if (rig.parents[j] < 0 && (root < 0 || rig.count[j] > rig.count[root])) root = j;
  for (let j = root, guard = 0; j >= 0 && guard < rig.n; guard++) {
    if (rig.children[j].length >= 2) return j;
    j = rig.children[j].length === 1 ? rig.children[j][0] : -1;
  }
  return root;
}

/** Follows the child with the farthest reach down to a leaf: a limb chain from `start`. */
function limbChain(rig: Rig, start: number): number[] {
  const chain = [start];
  let cur = start;
  for (let guard = 0; guard < rig.n && rig.children[cur].length > 0; guard++) {
    let next = rig.children[cur][0];
    let best = -1;
    for (const c of rig.children[cur]) {
      const r = reachThrough(rig, cur, c);
      if (r > best) { best = r; next = c; }
    }
    chain.push(next);
    cur = next;
  }
  return chain;
}

/** Index a in [0, maxStart] maximizing the lengths of segments a and a+1 (upper and lower limb). */
function limbStart(rig: Rig, chain: readonly number[], maxStart: number): number {
  let best = 0, bestLen = -1;
  for (let a = 0; a <= Math.min(maxStart, chain.length - 2); a++) {
    const l = dist(rig.w, chain[a], chain[a + 1]) + (a + 2 < chain.length ? dist(rig.w, chain[a + 1], chain[a + 2]) : 0);
    if (l > bestLen + 1e-9) { bestLen = l; best = a; }
  }
  return best;
}

/** 'left' or 'right' by a majority of the side words in the chain's joint names, else null. */
function namedSide(rig: Rig, chain: readonly number[]): 'left' | 'right' | null {
  let l = 0, r = 0;
  for (const j of chain) {
    const s = parseBoneName(rig.names[j]).side;
    if (s === 'left') l++; else if (s === 'right') r++;
  }
  return l > r ? 'left' : r > l ? 'right' : null;
}

/** Orders a pair of chains [left, right], by names when they disagree, else by position. */
function sidePair(rig: Rig, a: number[], b: number[], bones: BoneIndices, centre: number): [number[], number[]] {
  const sa = namedSide(rig, a), sb = namedSide(rig, b);
  if (sa && sb && sa !== sb) return sa === 'left' ? [a, b] : [b, a];
  if (sa && !sb) return sa === 'left' ? [a, b] : [b, a];
  if (sb && !sa) return sb === 'left' ? [b, a] : [a, b];
  const frame = estimateBodyFrame(rig, bones);
  const u = frame.up, f = frame.forward;
  const left = [u[1] * f[2] - u[2] * f[1], u[2] * f[0] - u[0] * f[2], u[0] * f[1] - u[1] * f[0]];
  const side = (c: number[]): number => {
    const p = 3 * c[0], q = 3 * centre;
    return (rig.w[p] - rig.w[q]) * left[0] + (rig.w[p + 1] - rig.w[q + 1]) * left[1] + (rig.w[p + 2] - rig.w[q + 2]) * left[2];
  };
  return side(a) >= side(b) ? [a, b] : [b, a];
}

/** Assigns a leg chain to bones of one side. */
function assignLeg(rig: Rig, chain: readonly number[], side: 'left' | 'right', out: BoneIndices): void {
  if (chain.length === 0) return;
  const a = limbStart(rig, chain, 1);
  const names: HumanoidBoneName[] = side === 'left'
    ? ['leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'leftToes'] : ['rightUpperLeg', 'rightLowerLeg', 'rightFoot', 'rightToes'];
  for (let k = 0; k < 4 && a + k < chain.length; k++) out[names[k]] = chain[a + k];
}

/** Assigns an arm chain (shoulder?, upper, lower, hand) to bones of one side. */
function assignArm(rig: Rig, chain: readonly number[], side: 'left' | 'right', out: BoneIndices): void {
  if (chain.length === 0) return;
  const a = limbStart(rig, chain, 2);
  const names: HumanoidBoneName[] = side === 'left'
    ? ['leftUpperArm', 'leftLowerArm', 'leftHand'] : ['rightUpperArm', 'rightLowerArm', 'rightHand'];
  for (let k = 0; k < 3 && a + k < chain.length; k++) out[names[k]] = chain[a + k];
  if (a >= 1) out[side === 'left' ? 'leftShoulder' : 'rightShoulder'] = chain[a - 1];
}

/** The neck chain above the arms' branch: neck and head. */
function assignNeck(rig: Rig, start: number, out: BoneIndices): void {
  const chain = [start];
  let cur = start;
  for (let guard = 0; guard < rig.n && rig.children[cur].length === 1; guard++) {
    cur = rig.children[cur][0];
    chain.push(cur);
  }
  let head = chain.length - 1;
  if (rig.children[cur].length === 0 && chain.length >= 3) {
    // a leaf after the head is its top end when it is the longest segment
    const last = dist(rig.w, chain[head - 1], chain[head]), prev = dist(rig.w, chain[head - 2], chain[head - 1]);
    if (last > 1.3 * prev) head -= 1;
  }
  out.head = chain[head];
  if (head >= 1) out.neck = chain[0];
}

/** Torso joints between hips and the branch: spine, chest, upperChest by position. */
function assignTorso(path: readonly number[], out: BoneIndices): void {
  const slots: HumanoidBoneName[] = ['spine', 'chest', 'upperChest'];
  if (path.length <= 3) {
    for (let k = 0; k < path.length; k++) out[slots[k]] = path[k];
    return;
  }
  out.spine = path[0];
  out.chest = path[Math.round((path.length - 1) / 2)];
  out.upperChest = path[path.length - 1];
}

/** The shape-based mapping of a rig (see the file comment). */
export function guessTopology(rig: Rig): TopologyGuess {
  const bones: BoneIndices = {};
  const empty = { bones, arms: { left: [], right: [] }, legs: { left: [], right: [] } };
  if (rig.n > MAX_SHAPE_JOINTS) return empty;
  const hips = findHips(rig);
  if (hips < 0) return empty;
  bones.hips = hips;
  const kids = substantialKids(rig, hips);
  const all = kids.length > 0 ? kids : [...rig.children[hips]];
  if (all.length === 0) return empty;
  let spineKid = all[0];
  for (const c of all) if (rig.count[c] > rig.count[spineKid]) spineKid = c;
  const legPair = similarPair(rig, hips, all.filter((c) => c !== spineKid));
  // spine walk up to the arms' branch
  const path: number[] = [];
  let branch = -1, arms: [number, number] | null = null, neckStart = -1;
  const centroid = new Float64Array(3);
  for (let cur = spineKid, guard = 0; cur >= 0 && guard < rig.n; guard++) {
    path.push(cur);
    const subs = substantialKids(rig, cur);
    if (subs.length >= 2) {
      // the child whose subtree lies most along the spine is the neck; two alike others are arms
      const sx = rig.w[3 * cur] - rig.w[3 * hips], sy = rig.w[3 * cur + 1] - rig.w[3 * hips + 1], sz = rig.w[3 * cur + 2] - rig.w[3 * hips + 2];
      const sl = Math.sqrt(sx * sx + sy * sy + sz * sz) || 1;
      let up = -1, upDot = -Infinity;
      for (const c of rig.children[cur]) {
        subtreeCentroid(rig, c, centroid);
        const dx = centroid[0] - rig.w[3 * cur], dy = centroid[1] - rig.w[3 * cur + 1], dz = centroid[2] - rig.w[3 * cur + 2];
        const dl = Math.sqrt(dx * dx + dy * dy + dz * dz) || 1;
        const d = (dx * sx + dy * sy + dz * sz) / (dl * sl);
        if (d > upDot) { upDot = d; up = c; }
      }
      const armKids = subs.filter((c) => c !== up);
      if (armKids.length >= 2) {
        branch = cur;
        arms = similarPair(rig, cur, armKids);
        neckStart = up;
        break;
      }
    }
    let next = -1;
    for (const c of rig.children[cur]) if (next < 0 || rig.count[c] > rig.count[next]) next = c;
    cur = next;
  }
  if (branch < 0) {
    // no arms found: the path is spine and neck together; take its end as the head
    if (path.length > 0) bones.head = path[path.length - 1];
    if (path.length > 1) assignTorso(path.slice(0, -1), bones);
  } else {
    assignTorso(path, bones);
    if (neckStart >= 0) assignNeck(rig, neckStart, bones);
  }
  let legsL: number[] = [], legsR: number[] = [];
  if (legPair) {
    const a = limbChain(rig, legPair[0]), b = limbChain(rig, legPair[1]);
    // a tentative labelling for the body frame: its toes give forward whichever side is which
    const tentative: BoneIndices = { hips, head: bones.head, neck: bones.neck, spine: bones.spine };
    assignLeg(rig, a, 'left', tentative);
    assignLeg(rig, b, 'right', tentative);
    [legsL, legsR] = sidePair(rig, a, b, tentative, hips);
    assignLeg(rig, legsL, 'left', bones);
    assignLeg(rig, legsR, 'right', bones);
  }
  let armsL: number[] = [], armsR: number[] = [];
  if (arms) {
    const a = limbChain(rig, arms[0]), b = limbChain(rig, arms[1]);
    [armsL, armsR] = sidePair(rig, a, b, bones, branch);
    assignArm(rig, armsL, 'left', bones);
    assignArm(rig, armsR, 'right', bones);
  }
  return { bones, arms: { left: armsL, right: armsR }, legs: { left: legsL, right: legsR } };
}
