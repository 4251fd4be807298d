/**
 * Every scene of public/assets/scenes (and its subfolders) loads, validates as a scene
 * document and runs: the example scenes 600 frames with behavior (each event that should
 * have happened did), the navigation scenarios 30 frames. The examples are what
 * scripts/build-scenes.ts writes.
 */
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createBuiltinClips, BUILTIN_GESTURE_NAMES } from '../../../src/assets/clips/index.ts';
import { createNodeRegistry } from '../../../src/behavior/tree/index.ts';
import { createStandardRegistry, loadRapier } from '../../../src/choreographers/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import { jsonPath } from '../../../src/core/diagnostics/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { initRecast, recastNavigatorFactory } from '../../../src/nav-recast/index.ts';
import { createSceneSimulation, validateSceneDocument } from '../../../src/runtime/scene/index.ts';

const DIR = 'public/assets/scenes';
const files = readdirSync(DIR, { recursive: true, encoding: 'utf8' }).filter((f) => f.endsWith('.json')).sort();
const hasClip = (_a: string | undefined, clip: string) => (BUILTIN_GESTURE_NAMES as readonly string[]).includes(clip);

async function load(file: string) {
  const registry = createStandardRegistry({ rapier: await loadRapier() });
  const v = validateSceneDocument(JSON.parse(readFileSync(`${DIR}/${file}`, 'utf8')), { registry, nodes: createNodeRegistry(), hasClip });
  if (!v.ok) throw new Error(`${file}: ${v.diagnostics.map((d) => `${d.code} at ${jsonPath(d.path)}: ${d.message}`).join('\n')}`);
  await initRecast();
  const sim = createSceneSimulation(v.scene, v.library, {
    registry, clips: createClipLibrary(createBuiltinClips(createReferenceHumanoid())), poseKernel: 'js',
    navigation: { navigators: { recast: recastNavigatorFactory } },
  });
  return { v, sim };
}

describe('the example scenes', () => {
  it('are the files scripts/build-scenes.ts writes, and there are all of them', () => {
    expect(files).toEqual(expect.arrayContaining(['plaza.json', 'conversation.json', 'theatre.json', 'nav/doorway-40.json']));
    execFileSync(process.execPath, ['--import', 'tsx', 'scripts/build-scenes.ts', '--check'], { stdio: 'pipe' });
  });

  for (const file of files.filter((f) => f.startsWith('nav/'))) {
    it(`${file} validates and runs`, async () => {
      const { v, sim } = await load(file);
      expect(v.scene.schemaVersion).toBe(2);
      sim.step(30);
      expect(Number.isFinite(sim.poseHash())).toBe(true);
      expect(sim.diagnostics()).toEqual([]);
      sim.dispose();
    }, 60_000);
  }

  it('plaza: wandering, the meeting, the phone call and the ball all happen in 600 frames', async () => {
    const { sim } = await load('plaza.json');
    sim.step(600);
    expect(sim.diagnostics()).toEqual([]);
    const events = sim.stage.scheduler.log.filter((l) => 'kind' in l && l.kind === 'event').map((l) => ('event' in l ? `${l.event}:${l.status}` : ''));
    expect(events).toContain('conversation#1:running');
    expect(events.some((e) => e.startsWith('phone-call#') && e.endsWith(':running'))).toBe(true);
    expect(sim.balls.hits.map((h) => h.actor)).toEqual(['cat']);
    expect(events.some((e) => e.startsWith('flinch#') && e.endsWith(':success'))).toBe(true);
    const moved = sim.world.characters.filter((c) => c.id !== 'cat' && Math.hypot(c.root.velocity[0], c.root.velocity[2]) > 0.2).length;
    expect(moved).toBeGreaterThanOrEqual(4);
    sim.dispose();
  }, 120_000);

  it('conversation: the Figure 7 event succeeds', async () => {
    const { sim } = await load('conversation.json');
    let f = 0;
    const status = () => sim.stage.scheduler.event('conversation#1')?.status;
    while (f < 3600 && status() !== 'success' && status() !== 'failure') { sim.step(30); f += 30; }
    expect(status()).toBe('success');
    sim.dispose();
  }, 120_000);

  it('theatre: eight characters sit on eight different seats', async () => {
    const { sim } = await load('theatre.json');
    let f = 0;
    const done = () => sim.world.characters.every((c) => sim.stage.scheduler.event(`find-seat#${sim.world.characters.indexOf(c) + 1}`)?.status === 'success');
    while (f < 3600 && !done()) { sim.step(60); f += 60; }
    expect(done()).toBe(true);
    // the row's seats are 0.7 m apart, centred on x = 0: seat k at x = (k - 4.5) * 0.7
    const seatOf = sim.world.characters.map((c) => (c.root.position[0] / 0.7) + 4.5);
    for (const k of seatOf) expect(Math.abs(k - Math.round(k))).toBeLessThan(0.15);
    expect(new Set(seatOf.map(Math.round)).size).toBe(8);
    expect(sim.world.characters.every((c) => sim.character(c.id)?.body.state('SitDown') === 'success')).toBe(true);
    sim.dispose();
  }, 180_000);
});
