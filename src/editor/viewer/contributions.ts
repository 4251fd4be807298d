/**
 * Which choreographers make each joint of a character's final pose, and by what share (the
 * coordinator's provenance shares at the output, computed from the blend weights: DESIGN.md
 * section 4): rows for the inspector's table, and each joint's dominant choreographer for
 * colouring the final skeleton's bones. Pure: runs in Node.
 *
 * Shares come from weights alone, so a transformer that is idle this frame still holds its
 * weight's share although it only passes its input on (the default character type's ragdoll
 * sits at wp = 0.999 and is idle until a hit: by weight it "owns" 99.9 % of every joint).
 * Each row therefore also gives the effective shares: the shares of the passive transformers
 * (Coordinator.isPassive) handed to the other contributors in proportion (exact for the usual
 * bypass blend, where the transformer and the rest blend the same input), and the bones are
 * coloured by those.
 */
import type { Coordinator } from '../../core/coordinator/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';

/** One joint's row: its name and each contributing choreographer's share (shares > 0 only). */
export interface ContributionRow {
  readonly joint: string;
  /** The shares as the coordinator computes them (shareOf). */
  readonly shares: Readonly<Record<string, number>>;
  /** The same with idle transformers seen through (their share given to the rest, in proportion). */
  readonly effective: Readonly<Record<string, number>>;
}

/** What the share functions read of a coordinator. */
export type ShareSource = Pick<Coordinator, 'plan' | 'choreographerIds' | 'shareOf' | 'status' | 'isPassive'>;

/** A coordinator's share views, looked up once (shareOf makes a view per call). */
export interface BoundShares {
  readonly ids: readonly string[];
  /** Per choreographer (ids' order): its live share of every joint. */
  readonly shares: readonly Float32Array[];
  /** Per choreographer: 1 for a transformer. */
  readonly transformer: Uint8Array;
  /** Per choreographer: 1 for a transformer that is idle now (refreshIdle writes it). */
  readonly idle: Uint8Array;
}

/** Shares below this count as none (float noise of products of weights). */
export const MIN_SHARE = 1e-6;

/** Looks up every choreographer's share view and kind (bind-time: allocates). */
export function bindShares(coordinator: ShareSource): BoundShares {
  const ids = [...coordinator.choreographerIds()];
  const kinds = new Map(coordinator.plan.choreographers.map((c) => [c.nodeId, c.kind] as const));
  return {
    ids,
    shares: ids.map((id) => coordinator.shareOf(id) ?? new Float32Array(0)),
    transformer: Uint8Array.from(ids, (id) => (kinds.get(id) === 'transformer' ? 1 : 0)),
    idle: new Uint8Array(ids.length),
  };
}

/** Marks the transformers that are idle now. Allocates: no. */
export function refreshIdle(bound: BoundShares, coordinator: ShareSource): void {
  for (let c = 0; c < bound.ids.length; c++) {
    bound.idle[c] = bound.transformer[c] === 1 && coordinator.isPassive(bound.ids[c]) ? 1 : 0;
  }
}

/**
 * The table rows of a character: one per joint, in skeleton order (see the file comment for
 * the two kinds of shares). A joint nobody owns has no shares: it keeps the rest pose. The
 * shares of an owned joint sum to 1, and so do its effective shares. Allocates (it is for a
 * table, not a frame).
 */
export function contributionRows(coordinator: ShareSource, skeleton: SkeletonDef): ContributionRow[] {
  const bound = bindShares(coordinator);
  refreshIdle(bound, coordinator);
  return skeleton.jointNames.map((joint, j) => {
    const shares: Record<string, number> = {}, effective: Record<string, number> = {};
    let rest = 0;
    for (let c = 0; c < bound.ids.length; c++) {
      const s = bound.shares[c][j] ?? 0;
      if (s <= MIN_SHARE) continue;
      shares[bound.ids[c]] = s;
      if (bound.idle[c] === 0) rest += s;
    }
    for (const [id, s] of Object.entries(shares)) {
      const idle = bound.idle[bound.ids.indexOf(id)] === 1;
      if (rest <= MIN_SHARE) effective[id] = s;
      else if (!idle) effective[id] = s / rest;
    }
    return { joint, shares, effective };
  });
}

/**
 * The index (in `bound.ids`) of the choreographer with the largest effective share of joint
 * j (idle transformers count only where nobody else contributes), or -1 when none has any.
 * Call refreshIdle first in the frame. Allocates: no.
 */
export function dominantChoreographer(bound: BoundShares, j: number): number {
  let best = -1, bestShare = MIN_SHARE, idleBest = -1, idleShare = MIN_SHARE;
  for (let c = 0; c < bound.shares.length; c++) {
    const s = bound.shares[c][j];
    if (bound.idle[c] === 1) { if (s > idleShare) { idleShare = s; idleBest = c; } }
    else if (s > bestShare) { bestShare = s; best = c; }
  }
  return best >= 0 ? best : idleBest;
}
