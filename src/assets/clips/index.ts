/**
 * The motion clips authored by the project, generated for a given skeleton so that leg
 * lengths and proportions fit it (see README.md in this folder for the list, the
 * conventions and the metadata each clip carries).
 */
import type { ClipDef } from '../../core/clip/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { CONVERSATION_GESTURES } from './conversation.ts';
import { createGestureClip } from './gesture-clip.ts';
import { GESTURES } from './gestures.ts';
import { createIdleClip } from './idle.ts';
import { createLocomotionClip, LOCOMOTION_RECIPES } from './locomotion.ts';
import { createFlinchClip, createJumpClip } from './reactions.ts';
import { createClipRig } from './rig.ts';
import { createSitDownClip, createSitIdleClip, createStandUpClip } from './sit.ts';
import { createTurnClip, TURN_RATE } from './turn.ts';

export { SEAT_HEIGHT, sitGeometry, type SitGeometry } from './sit.ts';
export { TURN_RATE } from './turn.ts';

/** The built-in clips' names, in the order {@link createBuiltinClips} returns them. */
export const BUILTIN_CLIP_NAMES = [
  'idle', 'walk', 'run', 'walk-backward', 'strafe-left', 'strafe-right', 'turn-left', 'turn-right',
  'sit-down', 'sit-idle', 'stand-up',
  'wave', 'point', 'beckon', 'shrug', 'nod', 'head-shake',
  'beat-open-palms', 'beat-chop', 'beat-sweep', 'phone-to-ear', 'hand-over', 'take',
  'jump', 'flinch',
] as const;

/** One built-in clip name. */
export type BuiltinClipName = (typeof BUILTIN_CLIP_NAMES)[number];

/** The event names of a foot landing (at the start of each of its foot contacts). */
export const FOOTSTEP_EVENTS = { left: 'footstepLeft', right: 'footstepRight' } as const;

/** The gesture clips (upper body only: no hips or leg joint). */
export const BUILTIN_GESTURE_NAMES: readonly BuiltinClipName[] = [
  'wave', 'point', 'beckon', 'shrug', 'nod', 'head-shake',
  'beat-open-palms', 'beat-chop', 'beat-sweep', 'phone-to-ear', 'hand-over', 'take',
];

/**
 * The built-in clips for `skeleton`, one per {@link BUILTIN_CLIP_NAMES} entry in that order,
 * on canonical bone names. The skeleton needs the canonical hips, spine, head, legs down to
 * the feet and arms down to the hands, identity rest rotations, a T-pose facing +Z with Y up
 * in metres, standing on y = 0; toes, shoulders, neck, chest, upperChest and fingers are
 * used when present. Throws (`[clips] ...`) otherwise. Deterministic: the same skeleton gives
 * the same clips, bit for bit. Bind-time: allocates (about 0.1 s for all of them, warm).
 */
export function createBuiltinClips(skeleton: SkeletonDef): ClipDef[] {
  const rig = createClipRig(skeleton);
  const gestures = { ...GESTURES, ...CONVERSATION_GESTURES };
  const make = (name: BuiltinClipName): ClipDef => {
    if (name === 'idle') return createIdleClip(rig);
    if (name in LOCOMOTION_RECIPES) return createLocomotionClip(rig, name, LOCOMOTION_RECIPES[name]);
    if (name === 'turn-left') return createTurnClip(rig, name, TURN_RATE);
    if (name === 'turn-right') return createTurnClip(rig, name, -TURN_RATE);
    if (name === 'sit-down') return createSitDownClip(rig);
    if (name === 'sit-idle') return createSitIdleClip(rig);
    if (name === 'stand-up') return createStandUpClip(rig);
    if (name === 'jump') return createJumpClip(rig);
    if (name === 'flinch') return createFlinchClip(rig);
    const spec = gestures[name];
    if (!spec) throw new Error(`[clips] no recipe for the built-in clip "${name}"`);
    return createGestureClip(rig, name, spec);
  };
  return BUILTIN_CLIP_NAMES.map(make);
}
