/**
 * The viewport's overlays: their names, which are on by default, and the contract each one
 * keeps (a three.js object the viewport shows or hides, an update that runs only while it is
 * on, and dispose).
 */
import type * as THREE from 'three';
import type { CharacterEntry } from './character-views.ts';

/** The overlays, each toggled on its own. */
export const OVERLAY_NAMES = ['shadows', 'contributions', 'navmesh', 'paths', 'triggers', 'speech', 'held'] as const;

/** An overlay's name. */
export type OverlayName = (typeof OVERLAY_NAMES)[number];

/** Which overlays are on. */
export type OverlayState = Readonly<Record<OverlayName, boolean>>;

/** What a fresh viewport shows: the speech bubbles and held things; the debug views are off. */
export const DEFAULT_OVERLAYS: OverlayState = {
  shadows: false, contributions: false, navmesh: false, paths: false, triggers: false, speech: true, held: true,
};

/** What an overlay's update sees of the frame being drawn. */
export interface OverlayFrame {
  /** The selected character, when a character is selected. */
  readonly selected: CharacterEntry | undefined;
  /** Simulated seconds. */
  readonly time: number;
  readonly camera: THREE.PerspectiveCamera;
  /** The drawing size, CSS pixels. */
  readonly width: number;
  readonly height: number;
}

/** One overlay. */
export interface Overlay {
  /** Added to the scene once; the viewport sets its `visible`. */
  readonly object: THREE.Object3D;
  /** Brings the overlay up to date; called only while it is on. Allocates: no. */
  update(frame: OverlayFrame): void;
  /** Called when the overlay is turned off (a DOM overlay hides its elements). */
  hide?(): void;
  dispose(): void;
}
