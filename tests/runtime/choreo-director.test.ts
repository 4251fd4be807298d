/**
 * The choreographers demo's script on the default character type (the Figure 3 graph plus
 * jump), run headless: each solo and the full graph produce finite poses with the feet on
 * the ground, the capabilities succeed, and the seat is reached.
 */
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import { createBuiltinClips, sitGeometry } from '../../src/assets/clips/index.ts';
import { createStandardRegistry, loadRapier, type RapierModule } from '../../src/choreographers/index.ts';
import { createClipLibrary } from '../../src/core/clip/index.ts';
import { validateWorldScene } from '../../src/core/scene/index.ts';
import { createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { createChoreoDirector, type CharacterTypeDoc, type DemoSolo } from '../../src/runtime/choreo-demo/choreo-director.ts';

const defaultType = JSON.parse(readFileSync(new URL('../../public/assets/character-types/default.json', import.meta.url), 'utf8')) as CharacterTypeDoc;
let rapier: RapierModule;
beforeAll(async () => { rapier = await loadRapier(); });

function director(solo: DemoSolo) {
  const skeleton = createReferenceHumanoid();
  const g = sitGeometry(skeleton);
  return createChoreoDirector({
    registry: createStandardRegistry({ rapier }), clips: createClipLibrary(createBuiltinClips(skeleton)),
    characterType: defaultType, solo, seat: { back: -g.seatPoint[2], height: g.seatPoint[1] },
  });
}

/** World y of the toes joints (model y + root y: the root never tilts). */
function toesHeights(d: ReturnType<typeof director>): number[] {
  const c = d.character, names = c.skeleton.jointNames;
  return ['leftToes', 'rightToes'].map((n) => c.worldT[3 * names.indexOf(n) + 1] + c.root.position[1]);
}

describe('the default character type', () => {
  test('validates against the standard registry, capabilities included', () => {
    const v = validateWorldScene({
      seed: 1, characterTypes: [defaultType], characters: [{ id: 'a', type: defaultType.id }],
    }, createStandardRegistry({ rapier }));
    expect(v.diagnostics).toEqual([]);
    expect(v.ok).toBe(true);
  });

  test('parameters outside a choreographer\'s schema are refused with a diagnostic naming the node', () => {
    const bad = structuredClone(defaultType) as { posegraph: { nodes: { id: string; params?: object }[] } };
    bad.posegraph.nodes.find((n) => n.id === 'gaze')!.params = { reactionTime: 1.5 };
    bad.posegraph.nodes.find((n) => n.id === 'reach')!.params = { maxIterations: 500 };
    const v = validateWorldScene({
      seed: 1, characterTypes: [bad], characters: [{ id: 'a', type: defaultType.id }],
    }, createStandardRegistry({ rapier }));
    expect(v.ok).toBe(false);
    const params = v.diagnostics.filter((d) => d.code === 'posegraph/choreographer-params');
    expect(params).toHaveLength(2);
    expect(params.map((d) => d.message).join(' ')).toMatch(/gaze[\s\S]*reach|reach[\s\S]*gaze/);
  });

  test('the full script: finite poses, the lower foot on the ground, capabilities that succeed', () => {
    const d = director('full');
    let worstLow = 0;
    for (let f = 0; f < 600; f++) {
      d.step(1);
      const p = d.character.pose;
      for (let k = 0; k < p.r.length; k++) if (!Number.isFinite(p.r[k])) throw new Error(`NaN at frame ${f}`);
      worstLow = Math.max(worstLow, Math.abs(Math.min(...toesHeights(d))));
    }
    expect(worstLow).toBeLessThan(0.06);
    expect(d.character.coordinator.getParam('wg')).toBeGreaterThan(0); // the wave ran
    expect(d.runner.outcome('ReachFor')).not.toBe('failure');
    // The root walked: it is no longer where it started.
    expect(Math.hypot(d.character.root.position[0] - 2.5, d.character.root.position[2])).toBeGreaterThan(1);
  });

  test('sit solo: the character sits on the seat and stands up again', () => {
    const d = director('sit');
    d.step(240);
    expect(d.character.coordinator.status('sit')).toMatch(/sitting|done/);
    expect(d.runner.outcome('SitDown')).toBe('success');
    d.step(300);
    expect(d.runner.outcome('StandUp')).toBe('success');
    expect(d.character.coordinator.getParamTarget('ws')).toBeLessThan(0.01);
  });

  test('push and jump solos succeed', () => {
    const push = director('ragdoll');
    push.step(300);
    expect(push.runner.outcome('Impulse')).toBe('success');
    const jump = director('jump');
    jump.step(240);
    expect(jump.runner.outcome('Jump')).toBe('success');
    expect(jump.character.root.position[2]).toBeGreaterThan(1.2);
  });
});
