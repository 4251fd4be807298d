/**
 * The environment a scene document runs in by default: the standard choreographer registry
 * (with Rapier for the physical reaction), the built-in clips on the reference humanoid plus
 * the demo clips, Recast navigation, the standard behavior nodes, and the clip check the
 * validator uses. Loading it instantiates Rapier's and Recast's WebAssembly once.
 */
import { BUILTIN_GESTURE_NAMES, createBuiltinClips } from '../../assets/clips/index.ts';
import { createNodeRegistry } from '../../behavior/tree/index.ts';
import { createDemoIdleClip, createDemoWaveClip, createStandardRegistry, loadRapier } from '../../choreographers/index.ts';
import { createClipLibrary, type ClipLibrary } from '../../core/clip/index.ts';
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';
import { createReferenceHumanoid } from '../../core/skeleton/index.ts';
import { initRecast, recastNavigatorFactory } from '../../nav-recast/index.ts';
import type { SimulationEnv } from './simulation.ts';
import type { SceneValidationOptions } from './validate.ts';

/** What loadStandardEnv gives: the validation options and the simulation's environment. */
export interface StandardEnv {
  readonly validation: SceneValidationOptions;
  readonly simulation: SimulationEnv;
}

/** What coordinators need: the standard registry (Rapier loaded) and the clips. */
export async function loadPoseEnv(): Promise<{ readonly registry: PoseNodeRegistry; readonly clips: ClipLibrary }> {
  const rapier = await loadRapier();
  return {
    registry: createStandardRegistry({ rapier }),
    clips: createClipLibrary([...createBuiltinClips(createReferenceHumanoid()), createDemoIdleClip(), createDemoWaveClip()]),
  };
}

/** Loads the standard environment (WebAssembly modules included). */
export async function loadStandardEnv(options: { readonly poseKernel?: 'wasm' | 'js' } = {}): Promise<StandardEnv> {
  const [{ registry, clips }] = await Promise.all([loadPoseEnv(), initRecast()]);
  const nodes = createNodeRegistry();
  const gestures = new Set<string>(BUILTIN_GESTURE_NAMES);
  return {
    validation: { registry, nodes, hasClip: (_actor, clip) => gestures.has(clip) },
    simulation: {
      registry, clips, nodes, navigation: { navigators: { recast: recastNavigatorFactory } },
      ...(options.poseKernel !== undefined ? { poseKernel: options.poseKernel } : {}),
    },
  };
}
