/**
 * Clicking and dragging in the viewport. A click (a press and release that moves less than
 * CLICK_SLOP pixels) selects what is under the pointer, or clears the selection on empty
 * ground. Pressing on the thing already selected and moving drags it on the ground plane
 * (the camera's orbit is held meanwhile) and reports where it was let go. Pressing anywhere
 * else and moving orbits the camera, as OrbitControls does. The press listener runs in the
 * capture phase, so it holds the orbit before OrbitControls sees the press.
 */
import * as THREE from 'three';
import type { PickTarget } from './pick-proxies.ts';

/** How far (CSS pixels) a press may move and still count as a click. */
export const CLICK_SLOP = 4;

/** What pointer input asks of the viewport. */
export interface PointerHost {
  /** The pickable thing under the pointer, or null. */
  pick(clientX: number, clientY: number): PickTarget | null;
  /** Where the pointer's ray meets the plane at height y, into out; false when it does not. */
  groundAt(clientX: number, clientY: number, y: number, out: THREE.Vector3): boolean;
  selection(): PickTarget | null;
  /** A click chose this (null: empty ground). */
  clicked(target: PickTarget | null): void;
  /** Where `target` is now, into out; false when it cannot be dragged (a held prop). */
  dragStart(target: PickTarget, out: THREE.Vector3): boolean;
  /** Drawn at (x, z) while dragged. */
  dragTo(target: PickTarget, x: number, z: number): void;
  /** Let go at `position`; null: the drag was cancelled. */
  dragEnd(target: PickTarget, position: readonly [number, number, number] | null): void;
  /** The camera control to hold while dragging. */
  readonly controls: { enabled: boolean };
}

function same(a: PickTarget | null, b: PickTarget | null): boolean {
  return a !== null && b !== null && a.kind === b.kind && a.id === b.id;
}

/** Listens on `element`; returns the function that stops listening. */
export function attachPointerInput(element: HTMLElement, host: PointerHost): () => void {
  let pointer = -1, startX = 0, startY = 0, moved = false;
  let pressed: PickTarget | null = null;
  let dragging: PickTarget | null = null;
  /** The dragged thing's position when grabbed, and the grab point on its plane. */
  const origin = new THREE.Vector3(), grab = new THREE.Vector3(), at = new THREE.Vector3();

  const down = (e: PointerEvent): void => {
    if (e.button !== 0 || !e.isPrimary) return;
    pointer = e.pointerId; startX = e.clientX; startY = e.clientY; moved = false;
    pressed = host.pick(e.clientX, e.clientY);
    dragging = null;
    if (same(pressed, host.selection()) && pressed !== null && host.dragStart(pressed, origin) && host.groundAt(e.clientX, e.clientY, origin.y, grab)) {
      dragging = pressed;
      host.controls.enabled = false;
      element.setPointerCapture?.(e.pointerId);
    }
  };
  const move = (e: PointerEvent): void => {
    if (e.pointerId !== pointer) return;
    if (!moved && Math.abs(e.clientX - startX) + Math.abs(e.clientY - startY) > CLICK_SLOP) moved = true;
    if (dragging === null || !moved || !host.groundAt(e.clientX, e.clientY, origin.y, at)) return;
    host.dragTo(dragging, origin.x + at.x - grab.x, origin.z + at.z - grab.z);
  };
  const finish = (e: PointerEvent, cancelled: boolean): void => {
    if (e.pointerId !== pointer) return;
    pointer = -1;
    if (dragging !== null) {
      const ok = !cancelled && moved && host.groundAt(e.clientX, e.clientY, origin.y, at);
      host.dragEnd(dragging, ok ? [origin.x + at.x - grab.x, origin.y, origin.z + at.z - grab.z] : null);
      host.controls.enabled = true;
      element.releasePointerCapture?.(e.pointerId);
    }
    if (!cancelled && !moved) host.clicked(pressed);
    dragging = null;
    pressed = null;
  };
  const up = (e: PointerEvent): void => finish(e, false);
  const cancel = (e: PointerEvent): void => finish(e, true);
  element.addEventListener('pointerdown', down, { capture: true });
  element.addEventListener('pointermove', move);
  element.addEventListener('pointerup', up);
  element.addEventListener('pointercancel', cancel);
  return () => {
    element.removeEventListener('pointerdown', down, { capture: true });
    element.removeEventListener('pointermove', move);
    element.removeEventListener('pointerup', up);
    element.removeEventListener('pointercancel', cancel);
    host.controls.enabled = true;
  };
}
