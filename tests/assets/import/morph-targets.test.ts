/**
 * readMorphTargetNames: the morph target names of a GLB's meshes (RobotExpressive's
 * expressions); readVrmExpressionNames: a VRM's expression names (1.0 and 0.x).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { readMorphTargetNames, readVrmExpressionNames } from '../../../src/assets/import/morph-targets.ts';

const CHARACTERS = '/work/shared/fixtures/characters';

describe('readMorphTargetNames', () => {
  test("RobotExpressive's head mesh has the morph targets Angry, Surprised and Sad", async () => {
    const names = await readMorphTargetNames(new Uint8Array(readFileSync(`${CHARACTERS}/RobotExpressive.glb`)));
    expect(names).toEqual(['Angry', 'Surprised', 'Sad']);
  });

  test('a model without morph targets gives none; bytes that are not glTF throw', async () => {
    expect(await readMorphTargetNames(new Uint8Array(readFileSync(`${CHARACTERS}/CesiumMan.glb`)))).toEqual([]);
    await expect(readMorphTargetNames(new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]))).rejects.toThrow();
  });

  test('VRM expression names: 1.0 presets and custom ones, 0.x blend shape groups; none without VRM', async () => {
    const v1 = glb({
      asset: { version: '2.0' }, extensionsUsed: ['VRMC_vrm'],
      extensions: { VRMC_vrm: { specVersion: '1.0', expressions: { preset: { happy: {}, angry: {}, blink: {}, aa: {} }, custom: { smirk: {} } } } },
    });
    expect(await readVrmExpressionNames(v1)).toEqual(['happy', 'angry', 'blink', 'aa', 'smirk']);
    const v0 = glb({
      asset: { version: '2.0' }, extensionsUsed: ['VRM'],
      extensions: { VRM: { blendShapeMaster: { blendShapeGroups: [{ name: 'Joy', presetName: 'joy' }, { name: 'Wink', presetName: 'unknown' }, { name: 'A', presetName: 'a' }] } } },
    });
    expect(await readVrmExpressionNames(v0)).toEqual(['joy', 'Wink', 'a']);
    expect(await readVrmExpressionNames(new Uint8Array(readFileSync(`${CHARACTERS}/sphere.vrm`)))).toEqual([]);
    expect(await readVrmExpressionNames(new Uint8Array(readFileSync(`${CHARACTERS}/RobotExpressive.glb`)))).toEqual([]);
  });
});

/** A GLB of one JSON chunk (no buffers). */
function glb(json: unknown): Uint8Array {
  let text = JSON.stringify(json);
  while (text.length % 4 !== 0) text += ' ';
  const body = new TextEncoder().encode(text);
  const out = new Uint8Array(12 + 8 + body.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // 'glTF'
  view.setUint32(4, 2, true);
  view.setUint32(8, out.length, true);
  view.setUint32(12, body.length, true);
  view.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(body, 20);
  return out;
}
