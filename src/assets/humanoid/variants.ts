/**
 * Variants of the built-in humanoid: plain-JSON definitions (a zod schema is the one source
 * of their type) that the generator turns into a skeleton, a mesh and a GLB.
 */
import { z } from '../../core/zod.ts';

const Color = z.string().regex(/^#[0-9a-f]{6}$/, 'an sRGB colour written #rrggbb (lower case)');

/** Clothes and body colours of a variant, sRGB `#rrggbb`. */
export const HumanoidColorsSchema = z.strictObject({
  skin: Color,
  hair: Color,
  shirt: Color,
  trousers: Color,
  shoes: Color,
});

/** One built-in humanoid variant. */
export const HumanoidVariantSchema = z.strictObject({
  /** Stable id; also the GLB's file name (`<id>.glb`). */
  id: z.string().regex(/^[a-z0-9][a-z0-9-]*$/),
  /** Standing height, sole to crown (hair included), in metres. */
  height: z.number().min(0.5).max(2.5),
  /** Shoulder and hip width factor. */
  build: z.number().min(0.8).max(1.3),
  /** Limb and trunk thickness factor (mesh only; the skeleton ignores it). */
  girth: z.number().min(0.8).max(1.3),
  /** Head height as a fraction of the standing height (0.13 an adult, about 0.16 a child). */
  headRatio: z.number().min(0.1).max(0.25),
  colors: HumanoidColorsSchema,
  hair: z.enum(['short', 'long', 'bun', 'none']),
  sleeves: z.enum(['long', 'short']),
  legs: z.enum(['trousers', 'shorts']),
});

/** One built-in humanoid variant (see {@link HumanoidVariantSchema}). */
export type HumanoidVariant = z.infer<typeof HumanoidVariantSchema>;

/** Clothes and body colours of a variant. */
export type HumanoidColors = z.infer<typeof HumanoidColorsSchema>;

/**
 * The built-in variants, in the order the manifest lists them: seven people of different
 * heights (1.30 to 1.93 m), builds, clothes and hair, the last a child.
 */
export const BUILTIN_VARIANTS: readonly HumanoidVariant[] = [
  {
    id: 'alex', height: 1.75, build: 1, girth: 1, headRatio: 0.13, hair: 'short', sleeves: 'long', legs: 'trousers',
    colors: { skin: '#e0b48e', hair: '#3b2a1e', shirt: '#3f6fb5', trousers: '#3a3f4b', shoes: '#2b2522' },
  },
  {
    id: 'maya', height: 1.62, build: 0.86, girth: 0.92, headRatio: 0.132, hair: 'long', sleeves: 'short', legs: 'trousers',
    colors: { skin: '#c68d64', hair: '#1e1714', shirt: '#c8463d', trousers: '#2f3e5c', shoes: '#f0efe9' },
  },
  {
    id: 'sam', height: 1.88, build: 1.2, girth: 1.12, headRatio: 0.125, hair: 'none', sleeves: 'short', legs: 'trousers',
    colors: { skin: '#8d5a3b', hair: '#1a1410', shirt: '#3f8a5a', trousers: '#c2b59b', shoes: '#4a3426' },
  },
  {
    id: 'lena', height: 1.68, build: 0.9, girth: 0.95, headRatio: 0.13, hair: 'bun', sleeves: 'long', legs: 'trousers',
    colors: { skin: '#f1cfb3', hair: '#d9b36a', shirt: '#e7e3d8', trousers: '#6b4a7a', shoes: '#2e2a33' },
  },
  {
    id: 'omar', height: 1.79, build: 1.08, girth: 1.25, headRatio: 0.13, hair: 'short', sleeves: 'long', legs: 'trousers',
    colors: { skin: '#a9734f', hair: '#121212', shirt: '#e0a22f', trousers: '#44524a', shoes: '#1e1e1e' },
  },
  {
    id: 'kai', height: 1.93, build: 0.95, girth: 0.9, headRatio: 0.125, hair: 'short', sleeves: 'short', legs: 'shorts',
    colors: { skin: '#d8a883', hair: '#7a3d1c', shirt: '#2b9aa0', trousers: '#4b4f58', shoes: '#c23b32' },
  },
  {
    id: 'mia', height: 1.3, build: 0.85, girth: 0.9, headRatio: 0.16, hair: 'long', sleeves: 'short', legs: 'shorts',
    colors: { skin: '#eac3a0', hair: '#8a5a2b', shirt: '#f2c84b', trousers: '#4661a8', shoes: '#e65f8e' },
  },
];
