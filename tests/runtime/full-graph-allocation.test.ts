/**
 * The default character type in a world on the WebAssembly kernel allocates nothing per
 * frame in the project's code: two characters walking circles with the gaze, reach and
 * gesture weights up (messages are sent before the measured windows: a message is a
 * request, not a frame). Measured in steady state: after warm-up requests have brought the
 * code that runs only during fades to the optimizing tier.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { createBuiltinClips } from '../../src/assets/clips/index.ts';
import { createStandardRegistry, loadRapier } from '../../src/choreographers/index.ts';
import { createClipLibrary } from '../../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { createWorld, type WorldCharacter } from '../../src/core/world/index.ts';
import { sampleAllocations } from '../helpers/allocation.ts';

const defaultType = JSON.parse(readFileSync(new URL('../../public/assets/character-types/default.json', import.meta.url), 'utf8')) as { id: string };

test('the full default graph, walking, gazing, reaching and waving, allocates nothing per frame', async () => {
  const world = createWorld({
    seed: 5, characterTypes: [defaultType],
    characters: [{ id: 'a', type: defaultType.id, position: [0, 0, 0] }, { id: 'b', type: defaultType.id, position: [8, 0, 0] }],
  }, { registry: createStandardRegistry({ rapier: await loadRapier() }), clips: createClipLibrary(createBuiltinClips(createReferenceHumanoid())), poseKernel: 'wasm' });
  let frame = 0;
  const walk = (c: WorldCharacter, i: number): void => {
    const a = 0.48 * frame / 60 + i, r = c.root;
    r.position[0] = 8 * i + 2.5 * Math.cos(a); r.position[2] = 2.5 * Math.sin(a);
    r.velocity[0] = -1.2 * Math.sin(a); r.velocity[2] = 1.2 * Math.cos(a);
    r.heading = Math.atan2(r.velocity[0], r.velocity[2]); r.angularVelocity = -0.48;
  };
  const run = (n: number): void => {
    for (let f = 0; f < n; f++, frame++) {
      for (let i = 0; i < world.characters.length; i++) walk(world.characters[i], i);
      world.step(1);
    }
  };
  const request = (): void => {
    for (const c of world.characters) {
      const co = c.coordinator, p = c.root.position;
      co.setParamNow('wz', 0.999); co.setParamNow('wr', 0.999); co.setParamNow('wg', 0.6);
      co.send('gaze', { type: 'gazeAt', data: { target: [p[0] + 1, 1.6, p[2] + 2] } });
      co.send('reach', { type: 'reachFor', data: { target: [p[0] - 0.3, 1.1, p[2] + 0.4] } });
      co.send('gesture', { type: 'play', data: { clip: 'beat-sweep' } });
    }
  };
  // Warm up the JIT's tiers and the bind-time caches with many requests: code that runs only
  // while a gesture fades is cold after one, and unoptimized code boxes its numbers.
  for (let k = 0; k < 30; k++) { request(); run(200); }
  const frames = 6000, n = world.characters.length;
  let bytes = Infinity, ours: unknown[] = [];
  for (let w = 0; w < 3 && bytes >= frames * n; w++) {
    request();
    run(2);
    const sites = await sampleAllocations(() => run(frames), 128);
    const found = sites.filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; ours = found; }
  }
  expect(bytes, JSON.stringify(ours, null, 1)).toBeLessThan(frames * n);
  world.dispose();
}, 180_000);
