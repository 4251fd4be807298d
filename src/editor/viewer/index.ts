/**
 * The editor's 3-D viewer: the framework-free viewport (createEditorViewport: the running
 * scene from a SceneSimulation, orbit camera, picking and dragging, overlays), the pure
 * pieces its overlays are made of (ghost skeletons, contributions, agent paths, speech
 * lines, pick proxies, choreographer colours), and the React wrapper `<Viewport>`.
 */
export * from './editor-viewport.ts';
export * from './viewport-content.ts';
export * from './overlay.ts';
export * from './orbit-camera.ts';
export * from './pick-proxies.ts';
export * from './choreographer-colors.ts';
export * from './contributions.ts';
export * from './ghost-skeleton.ts';
export * from './agent-path.ts';
export * from './speech-lines.ts';
export { type CharacterEntry, standingHeight } from './character-views.ts';
export { type ObjectEntry, HELD_JOINT, isHandheld } from './object-views.ts';
export { regionBox, REGION_HEIGHT } from './triggers-overlay.ts';
export { Viewport, type ViewportProps } from './viewport.tsx';
