/**
 * THE ONE PLACE where the built-in humanoid's clips are obtained, for `npm run assets` and
 * for the test that regenerates the committed GLBs in memory (so both always agree). The
 * clips come from the clip library (src/assets/clips), authored for each variant's skeleton;
 * after any change there, run `npm run assets` and commit public/assets/characters/.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { createBuiltinClips } from '../clips/index.ts';

/** The clips every built-in variant's GLB carries, authored for `skeleton`. Bind-time. */
export function builtinClipsFor(skeleton: SkeletonDef): readonly ClipDef[] {
  return createBuiltinClips(skeleton);
}
