/**
 * The gallery: the example scenes of public/assets/scenes, which scripts/build-scenes.ts
 * writes from src/runtime/scene/examples.ts (`exampleScenes` keys are the file names). There
 * is no manifest file, so the list lives here; a test checks it against exampleScenes.
 */

/** One example scene. */
export interface GalleryEntry {
  /** The file name without .json, as exampleScenes names it. */
  readonly id: string;
  readonly title: string;
  /** One line for the gallery. */
  readonly summary: string;
}

/** The example scenes, in the order the gallery shows them. */
export const GALLERY: readonly GalleryEntry[] = [
  { id: 'plaza', title: 'Plaza', summary: 'Eleven characters wander, two talk when they meet, one takes a call, a ball hits another.' },
  { id: 'conversation', title: 'Conversation (Figure 7)', summary: 'Two characters meet, face each other and trade gestures.' },
  { id: 'theatre', title: 'Theatre', summary: 'Eight characters find free seats in a row of ten.' },
];

/** The URL of an example scene, relative to the editor page. */
export function galleryUrl(id: string): string {
  return `assets/scenes/${encodeURIComponent(id)}.json`;
}
