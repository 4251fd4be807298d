/** The three.js viewer: the scene and camera, and views of skeletons and characters. */
export * from './viewer.ts';
export * from './skeleton-view.ts';
export * from './bone-radii.ts';
export * from './character-view.ts';
