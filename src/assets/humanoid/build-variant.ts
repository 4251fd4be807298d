/**
 * One variant's files as `npm run assets` writes them: the GLB (with the built-in clips)
 * and its manifest entry. The test that checks the committed files calls the same function.
 */
import { createHumanoidDocument } from './humanoid-glb.ts';
import { builtinClipsFor } from './builtin-clips.ts';
import type { CharacterEntry } from './character-manifest.ts';
import { createHumanoidModel } from './humanoid-mesh.ts';
import type { HumanoidVariant } from './variants.ts';
import { WebIO } from '@gltf-transform/core';

/** A variant's GLB bytes and manifest entry. */
export interface BuiltVariant {
  readonly glb: Uint8Array;
  readonly entry: CharacterEntry;
}

/** Builds `variant` with {@link builtinClipsFor} its skeleton. Deterministic. */
export async function buildVariantAsset(variant: HumanoidVariant): Promise<BuiltVariant> {
  const model = createHumanoidModel(variant);
  const clips = builtinClipsFor(model.skeleton);
  const glb = await new WebIO().writeBinary(createHumanoidDocument(model, clips));
  return {
    glb,
    entry: {
      id: variant.id,
      file: `${variant.id}.glb`,
      height: variant.height,
      build: variant.build,
      joints: model.skeleton.parents.length,
      vertices: model.mesh.positions.length / 3,
      triangles: model.mesh.indices.length / 3,
      bytes: glb.byteLength,
      clips: clips.map((c) => c.name),
    },
  };
}
