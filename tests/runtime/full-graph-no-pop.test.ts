/**
 * The issue's no-pop bar on the whole default graph: while the demo script walks, waves,
 * gazes, reaches, sits, stands, takes a push and jumps, no joint of the final pose turns
 * between two 60 Hz frames by more than the largest turn of that joint among the
 * choreographers' shadows that own it (its sources) in that frame, plus 3 degrees.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { createBuiltinClips, sitGeometry } from '../../src/assets/clips/index.ts';
import { createStandardRegistry, loadRapier } from '../../src/choreographers/index.ts';
import { createClipLibrary } from '../../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { createChoreoDirector, type CharacterTypeDoc } from '../../src/runtime/choreo-demo/choreo-director.ts';

const defaultType = JSON.parse(readFileSync(new URL('../../public/assets/character-types/default.json', import.meta.url), 'utf8')) as CharacterTypeDoc;

function angleDeg(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  const d = Math.abs(a[ao] * b[bo] + a[ao + 1] * b[bo + 1] + a[ao + 2] * b[bo + 2] + a[ao + 3] * b[bo + 3]);
  return (2 * Math.acos(Math.min(1, d)) * 180) / Math.PI;
}

test('the default graph never pops: each joint turns at most its sources\' largest turn + 3 degrees a frame', async () => {
  const rapier = await loadRapier();
  const skeleton = createReferenceHumanoid();
  const g = sitGeometry(skeleton);
  const d = createChoreoDirector({
    registry: createStandardRegistry({ rapier }), clips: createClipLibrary(createBuiltinClips(skeleton)),
    characterType: defaultType, solo: 'full', seat: { back: -g.seatPoint[2], height: g.seatPoint[1] },
  });
  const co = d.character.coordinator, plan = co.plan, nj = skeleton.parents.length;
  const sources = plan.choreographers.map((c) => ({ slot: c.slot, mask: c.mask }));
  const script: Record<number, () => void> = { 240: () => d.act('sit'), 480: () => d.act('stand'), 780: () => d.act('push'), 960: () => d.act('jump') };
  let prev = co.snapshot();
  let worst = -Infinity, worstAt = '';
  for (let f = 0; f < 1140; f++) {
    script[f]?.();
    d.step(1);
    const snap = co.snapshot();
    if (f > 0) {
      const out = plan.outputSlot;
      for (let j = 0; j < nj; j++) {
        let bound = 0;
        for (const s of sources) if (s.mask[j] === 1) bound = Math.max(bound, angleDeg(snap.slotR[s.slot], 4 * j, prev.slotR[s.slot], 4 * j));
        const excess = angleDeg(snap.slotR[out], 4 * j, prev.slotR[out], 4 * j) - bound;
        if (excess > worst) { worst = excess; worstAt = `${skeleton.jointNames[j]} at frame ${f}`; }
      }
    }
    prev = snap;
  }
  console.log(`full graph: worst excess over the sources' turn ${worst.toFixed(2)} deg (${worstAt})`);
  expect(d.runner.outcome('Jump')).toBe('success');
  expect(worst).toBeLessThanOrEqual(3);
});
