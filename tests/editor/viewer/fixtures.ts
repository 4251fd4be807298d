/**
 * Fixtures of the viewer tests: an example scene (public/assets/scenes) or a document built
 * from one, validated and running in a SceneSimulation with the standard environment and
 * the JavaScript blend kernel.
 */
import { readFileSync } from 'node:fs';
import { jsonPath } from '../../../src/core/diagnostics/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, type SceneDocument, type SceneSimulation } from '../../../src/runtime/scene/index.ts';

/** An example scene's JSON (parsed, not validated). */
export function exampleScene(name: 'conversation' | 'plaza' | 'theatre'): Record<string, unknown> {
  return JSON.parse(readFileSync(`public/assets/scenes/${name}.json`, 'utf8')) as Record<string, unknown>;
}

/** Validates `json` and starts it. Throws with the diagnostics when it is invalid. */
export async function runScene(json: unknown): Promise<{ readonly doc: SceneDocument; readonly sim: SceneSimulation }> {
  const env = await loadStandardEnv({ poseKernel: 'js' });
  const v = validateSceneDocument(json, env.validation);
  if (!v.ok) throw new Error(v.diagnostics.map((d) => `${d.code} at ${jsonPath(d.path)}: ${d.message}`).join('\n'));
  return { doc: v.scene, sim: createSceneSimulation(v.scene, v.library, env.simulation) };
}
