/**
 * The built-in humanoid's skinned mesh: every part (trunk, limbs, shoes, hands, neck, head,
 * face, hair) in the rest pose of the variant's skeleton, with vertex colours for skin, hair
 * and clothes.
 */
import type { SkeletonDef } from '../../core/skeleton/index.ts';
import { addArm, addShoe } from './body-parts.ts';
import { addHand } from './hand-parts.ts';
import { addHead, addNeck } from './head-parts.ts';
import { MeshBuilder, type Rgb, type SkinnedMeshData } from './mesh-builder.ts';
import { computeLandmarks, resolveProportions } from './proportions.ts';
import { createBuiltinSkeleton } from './skeleton.ts';
import { addTrunkAndLegs } from './trunk-legs.ts';
import type { PartContext, PartColors } from './tube.ts';
import type { HumanoidVariant } from './variants.ts';

/** A variant's skeleton and its mesh, bound at the skeleton's rest pose. */
export interface HumanoidModel {
  readonly variant: HumanoidVariant;
  readonly skeleton: SkeletonDef;
  readonly mesh: SkinnedMeshData;
}

/** One sRGB channel (0..1) to linear light (the glTF COLOR_0 space). */
function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** `#rrggbb` to linear RGB, each channel rounded to 1/65536 so files stay short and stable. */
export function hexToLinear(hex: string): Rgb {
  const n = Number.parseInt(hex.slice(1), 16);
  const ch = (shift: number): number => Math.round(srgbToLinear(((n >> shift) & 255) / 255) * 65536) / 65536;
  return [ch(16), ch(8), ch(0)];
}

/** Multiplies a colour by `k` (a darker or lighter shade), keeping it in 0..1. */
function shade(c: Rgb, k: number): Rgb {
  return [Math.min(1, c[0] * k), Math.min(1, c[1] * k), Math.min(1, c[2] * k)];
}

/** The part colours of a variant, linear. */
export function partColorsOf(variant: HumanoidVariant): PartColors {
  const c = variant.colors;
  const skin = hexToLinear(c.skin);
  return {
    skin,
    hair: hexToLinear(c.hair),
    shirt: hexToLinear(c.shirt),
    trousers: hexToLinear(c.trousers),
    shoes: hexToLinear(c.shoes),
    belt: shade(hexToLinear(c.trousers), 0.45),
    lips: shade(skin, 0.62),
    eyeWhite: hexToLinear('#f2efe8'),
    iris: hexToLinear('#2a2420'),
  };
}

/**
 * Builds the skeleton and skinned mesh of `variant`. Bind-time: allocates. Deterministic:
 * the same variant gives the same arrays, bit for bit.
 */
export function createHumanoidModel(variant: HumanoidVariant): HumanoidModel {
  const options = { height: variant.height, build: variant.build, headRatio: variant.headRatio };
  const skeleton = createBuiltinSkeleton(options);
  const proportions = resolveProportions(options);
  const builder = new MeshBuilder();
  const ctx: PartContext = {
    builder,
    proportions,
    marks: computeLandmarks(proportions),
    girth: variant.girth,
    colors: partColorsOf(variant),
    hair: variant.hair,
    sleeves: variant.sleeves,
    legs: variant.legs,
    skeleton,
  };
  addTrunkAndLegs(ctx);
  for (const side of [1, -1] as const) {
    addShoe(ctx, side);
    addArm(ctx, side);
    addHand(ctx, side);
  }
  addNeck(ctx);
  addHead(ctx);
  return { variant, skeleton, mesh: builder.build() };
}
