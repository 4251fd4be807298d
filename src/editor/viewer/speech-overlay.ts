/**
 * The `speech` overlay: what actors say, as speech bubbles above their heads, for as long as
 * each line lasts (speech-lines.ts reads the lines from the bodies). Bubbles are DOM elements
 * in a layer over the canvas, positioned by projecting a point above each character's head.
 * A bubble's style is written only when its text or its pixel position changes.
 */
import * as THREE from 'three';
import type { BodySpeech } from '../../behavior/body/index.ts';
import type { SceneSimulation } from '../../runtime/scene/index.ts';
import type { CharacterEntry } from './character-views.ts';
import type { Overlay, OverlayFrame } from './overlay.ts';
import { lineAt, type SpeakerSource } from './speech-lines.ts';

/** Metres above the top of the head the bubble's tip points at. */
const ABOVE_HEAD = 0.12;

const BUBBLE_STYLE: Partial<CSSStyleDeclaration> = {
  position: 'absolute', left: '0', top: '0', maxWidth: '180px', padding: '3px 8px', borderRadius: '10px',
  background: 'rgba(255,255,255,0.95)', color: '#1f2933', font: '12px/1.3 system-ui, sans-serif',
  boxShadow: '0 1px 3px rgba(0,0,0,0.25)', pointerEvents: 'none', whiteSpace: 'normal', display: 'none',
  willChange: 'transform',
};

interface Bubble {
  readonly entry: CharacterEntry;
  readonly speaker: SpeakerSource;
  readonly el: HTMLDivElement;
  line: BodySpeech | null;
  x: number;
  y: number;
}

const _v = new THREE.Vector3();
const NO_LINES: readonly BodySpeech[] = [];

/**
 * Builds the overlay: one bubble element per character in `layer` (an element over the
 * canvas, the canvas's size, with position relative or absolute). Bind-time: allocates.
 */
export function createSpeechOverlay(sim: SceneSimulation, characters: readonly CharacterEntry[], layer: HTMLElement): Overlay {
  const object = new THREE.Group();
  object.name = 'overlay-speech';
  const bubbles: Bubble[] = characters.map((entry) => {
    const el = layer.ownerDocument.createElement('div');
    Object.assign(el.style, BUBBLE_STYLE);
    el.dataset.testid = `viewport-speech-${entry.id}`;
    el.className = 'viewport-speech';
    layer.appendChild(el);
    // the simulation's character is looked up per call: a restore rebuilds the bodies
    const speaker: SpeakerSource = { id: entry.id, speech: () => sim.character(entry.id)?.body.speech() ?? NO_LINES };
    return { entry, speaker, el, line: null, x: NaN, y: NaN };
  });
  const hide = (b: Bubble): void => {
    if (b.line === null) return;
    b.line = null;
    b.el.style.display = 'none';
  };

  return {
    object,
    update(frame: OverlayFrame) {
      for (let i = 0; i < bubbles.length; i++) {
        const b = bubbles[i];
        const line = lineAt(b.speaker, frame.time);
        if (line === null) { hide(b); continue; }
        const p = b.entry.proxy.base;
        _v.set(p.x, p.y + b.entry.height + ABOVE_HEAD, p.z).project(frame.camera);
        if (_v.z > 1 || _v.z < -1) { hide(b); continue; }
        if (line !== b.line) {
          if (b.line === null) b.el.style.display = 'block';
          b.line = line;
          b.el.textContent = line.text;
        }
        const x = Math.round((_v.x * 0.5 + 0.5) * frame.width), y = Math.round((-_v.y * 0.5 + 0.5) * frame.height);
        if (x !== b.x || y !== b.y) {
          b.x = x; b.y = y;
          b.el.style.transform = `translate(${x}px, ${y}px) translate(-50%, -100%)`;
        }
      }
    },
    hide() { for (const b of bubbles) hide(b); },
    dispose() {
      for (const b of bubbles) b.el.remove();
      object.removeFromParent();
    },
  };
}
