/**
 * From the face choreographer to the mesh: RobotExpressive's morph target names come from the
 * character view, go to the coordinator, the face writes its Angry expression, and the view
 * puts the weight on the mesh's morph target influence of that name.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { importFile } from '../../src/assets/index.ts';
import { faceType } from '../../src/choreographers/index.ts';
import { createClipLibrary } from '../../src/core/clip/index.ts';
import { createChoreographerRegistry, createCoordinator, createPoseNodeRegistry } from '../../src/core/coordinator/index.ts';
import { compilePoseGraph } from '../../src/core/posegraph/index.ts';
import { loadCharacterView } from '../../src/viewer/index.ts';

const FILE = new URL('../../../shared/fixtures/characters/RobotExpressive.glb', import.meta.url);

test("a face expression reaches RobotExpressive's mesh through the character view's morph weights", async () => {
  const bytes = new Uint8Array(readFileSync(FILE));
  const imported = await importFile(bytes, 'RobotExpressive.glb');
  if (!imported.ok) throw new Error('import failed');
  const view = await loadCharacterView(bytes.slice().buffer, imported.skeleton, { translations: 'roots' });
  expect(view.morphTargets).toEqual(expect.arrayContaining(['Angry', 'Surprised', 'Sad']));
  const registry = createPoseNodeRegistry(createChoreographerRegistry([faceType]), [], []);
  const plan = compilePoseGraph({
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [{ id: 'face', type: 'choreographer', choreographer: 'face' }, { id: 'out', type: 'output' }],
    edges: [{ from: 'face', to: 'out' }],
  }, registry, imported.skeleton);
  const c = createCoordinator(plan, { registry, skeleton: imported.skeleton, clips: createClipLibrary([]), morphTargets: view.morphTargets });
  expect(c.send('face', { type: 'expression', data: { name: 'angry', weight: 1, fadeTime: 0.2 } })).toBe(true);
  const root = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
  for (let f = 0; f < 30; f++) c.update({ dt: 1 / 60, time: f / 60, frame: f }, root, { next: () => 0.5 });
  view.setMorphWeights(c.morphWeights);
  let angry = -1;
  view.object.traverse((o) => {
    const m = o as unknown as { morphTargetDictionary?: Record<string, number>; morphTargetInfluences?: number[] };
    if (m.morphTargetDictionary?.Angry !== undefined && m.morphTargetInfluences) angry = Math.max(angry, m.morphTargetInfluences[m.morphTargetDictionary.Angry]);
  });
  expect(angry).toBeGreaterThan(0.99);
  view.dispose();
});
