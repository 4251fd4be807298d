/**
 * The demo scene that `npm start` shows until the editor exists: one reference humanoid whose
 * coordinator blends an idle clip with an upper-body wave (weight wg), then turns the spine
 * to head with an aim offset (yaw and pitch parameters) behind a bypass blend (weight wa).
 */
import { createClipLibrary, type ClipLibrary } from '../core/clip/index.ts';
import type { PoseGraphDef } from '../core/posegraph/index.ts';
import type { WorldSceneInput } from '../core/scene/index.ts';
import { createWorld, type World } from '../core/world/index.ts';
import { createDemoIdleClip, createDemoWaveClip } from './demo-clips.ts';
import { createStandardRegistry } from './standard-registry.ts';

/** The demo pose graph. */
export function createDemoPoseGraph(): PoseGraphDef {
  return {
    kind: 'posegraph',
    schemaVersion: 1,
    params: {
      wg: { default: 0.999 },
      wa: { default: 0.999 },
      aimYaw: { default: 0.4, min: -1, max: 1, rate: 4 },
      aimPitch: { default: 0, min: -1, max: 1, rate: 4 },
    },
    nodes: [
      { id: 'idle', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'demo-idle' } },
      { id: 'wave', type: 'choreographer', choreographer: 'clipPlayer', params: { clip: 'demo-wave' }, joints: ['@upperBody'] },
      { id: 'blend1', type: 'blend' },
      { id: 'aim', type: 'choreographer', choreographer: 'aimOffset', params: { yawParam: 'aimYaw', pitchParam: 'aimPitch' } },
      { id: 'blend2', type: 'blend' },
      { id: 'output', type: 'output' },
    ],
    edges: [
      { from: 'idle', to: 'blend1', weight: '(1-wg)' },
      { from: 'wave', to: 'blend1', weight: 'wg' },
      { from: 'blend1', to: 'aim' },
      { from: 'blend1', to: 'blend2', weight: '(1-wa)' },
      { from: 'aim', to: 'blend2', weight: 'wa' },
      { from: 'blend2', to: 'output' },
    ],
  };
}

/** The demo world scene with one character. */
export function createDemoScene(seed = 1): WorldSceneInput {
  return {
    seed,
    characterTypes: [{ id: 'demo-humanoid', skeleton: { builtin: 'referenceHumanoid' }, posegraph: createDemoPoseGraph() }],
    characters: [{ id: 'ada', type: 'demo-humanoid', position: [0, 0, 0], heading: 0 }],
  };
}

/** The clips the demo uses. */
export function createDemoClips(): ClipLibrary {
  return createClipLibrary([createDemoIdleClip(), createDemoWaveClip()]);
}

/** A world running the demo scene. */
export function createDemoWorld(seed = 1): World {
  return createWorld(createDemoScene(seed), { registry: createStandardRegistry(), clips: createDemoClips() });
}
