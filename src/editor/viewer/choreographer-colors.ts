/**
 * One colour per choreographer id, the same in every character, session and overlay (the
 * ghost skeletons, the per-bone contributions and the inspector's table): the standard
 * choreographers of the default character type have fixed colours chosen to be told apart
 * (locomotion green, gesture blue and reach red, as in the paper's Figure 2);
 * any other id takes a colour of the palette by a hash of its name (FNV-1a), so it never
 * depends on which other choreographers a graph has.
 */

/** The fixed colours (sRGB hex) of the default character type's choreographers. */
const KNOWN: Readonly<Record<string, number>> = {
  locomotion: 0x27ae60,
  gesture: 0x2f80ed,
  reach: 0xeb5757,
  sit: 0x9b51e0,
  gaze: 0xf2994a,
  ragdoll: 0x828282,
  jump: 0x56ccf2,
  face: 0xf2c94c,
};

/** The palette other ids hash into. */
export const CHOREOGRAPHER_PALETTE: readonly number[] = [
  0x1b9e77, 0xd95f02, 0x7570b3, 0xe7298a, 0x66a61e, 0xe6ab02, 0xa6761d, 0x1f78b4, 0xb15928, 0x6a3d9a, 0x33a02c, 0xfb9a99,
];

/** The colour of joints no choreographer owns (they keep the rest pose). */
export const UNOWNED_COLOR = 0xb8bec6;

/** FNV-1a over the string's UTF-16 code units (32-bit). */
function fnv1a(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h;
}

/** The colour of choreographer `id` (sRGB hex). */
export function choreographerColor(id: string): number {
  return KNOWN[id] ?? CHOREOGRAPHER_PALETTE[fnv1a(id) % CHOREOGRAPHER_PALETTE.length];
}

/** The colour as CSS (`#rrggbb`), for the inspector. */
export function choreographerCssColor(id: string): string {
  return `#${choreographerColor(id).toString(16).padStart(6, '0')}`;
}
