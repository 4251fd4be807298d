/**
 * The running scene behind the editor: a document change rebuilds the simulation at the
 * same frame with the same poses a fresh run of the new document gives there; a slider's
 * default change goes to the coordinators without a rebuild; a layout change does nothing; a
 * document with errors leaves the last valid scene running; scrubbing back and forth lands
 * on the same poses with the recorded inputs; the play loop steps by elapsed time and speed.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { createSceneSimulation, type SceneDocument, type StandardEnv } from '../../../src/runtime/scene/index.ts';
import { applyChange } from '../../../src/editor/document/index.ts';
import { createSceneRunner } from '../../../src/editor/app/scene-runner.ts';
import { prepareRunnable } from '../../../src/editor/app/runnable-scene.ts';
import { manualFrames, quietConversation, standardEnv } from './fixtures.ts';

let env: StandardEnv;
let doc: SceneDocument;
beforeAll(async () => {
  env = await standardEnv();
  doc = quietConversation(env);
});

const runnerOf = (frames = manualFrames()) => createSceneRunner({ validation: env.validation, env: env.simulation, frames });
const set = (d: SceneDocument, path: (string | number)[], value: unknown): SceneDocument => applyChange(d, { op: 'set', path, value }) as SceneDocument;

/** The pose hash of a fresh simulation of `d` after `frames` frames, with `event` started at frame `at`. */
function freshHash(d: SceneDocument, frames: number, event?: { id: string; at: number }): number {
  const r = prepareRunnable(d, env.validation);
  if (!r.ok) throw new Error('not runnable');
  const sim = createSceneSimulation(r.scene, r.library, env.simulation);
  if (event !== undefined) { sim.step(event.at); sim.startEvent(event.id); }
  sim.step(frames - sim.frame);
  const h = sim.poseHash();
  sim.dispose();
  return h;
}

describe('scene runner', () => {
  it('rebuilds on a document change at the same frame, with the poses a fresh run gives there', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(30);
    expect(runner.startEvent('conversation').ok).toBe(true);
    runner.step(60);
    const moved = set(doc, ['characters', 0, 'position'], [-2, 0, -1]);
    runner.load(moved);
    const s = runner.state.getState();
    expect(s.frame).toBe(90);
    expect(s.builds).toBe(2);
    expect(s.sim?.poseHash()).toBe(freshHash(moved, 90, { id: 'conversation', at: 30 }));
    expect(s.sim?.poseHash()).not.toBe(freshHash(doc, 90, { id: 'conversation', at: 30 }));
    runner.dispose();
  });

  it('re-simulates a pose graph edit at the same frame: a new edge from gesture into the last blend changes the pose, a cycle is blocked', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(60);
    const before = runner.state.getState().sim?.poseHash();
    const edges = doc.characterTypes[0].posegraph.edges;
    const wired = set(doc, ['characterTypes', 0, 'posegraph', 'edges'], [...edges, { from: 'gesture', to: 'blend4' }]);
    runner.load(wired);
    const s = runner.state.getState();
    expect(s.frame).toBe(60);
    expect(s.sim?.poseHash()).not.toBe(before);
    expect(s.sim?.poseHash()).toBe(freshHash(wired, 60));
    runner.load(set(wired, ['characterTypes', 0, 'posegraph', 'edges'], [...edges, { from: 'gesture', to: 'blend4' }, { from: 'blend4', to: 'blend0' }]));
    expect(runner.state.getState().blocked.map((d) => d.code)).toContain('posegraph/cycle');
    expect(runner.state.getState().sim).toBe(s.sim);
    runner.dispose();
  });

  it('runs solo and mute: muting a choreographer re-simulates without its contribution', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(60);
    const before = runner.state.getState().sim?.poseHash();
    const muted = set(doc, ['characterTypes', 0, 'posegraph', 'layout'], { locomotion: { x: 0, y: 0, mute: true } });
    runner.load(muted);
    expect(runner.state.getState().builds).toBe(2);
    expect(runner.state.getState().sim?.poseHash()).not.toBe(before);
    runner.dispose();
  });

  it('sends a new parameter default to the running coordinators without rebuilding', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(10);
    const sim = runner.state.getState().sim;
    runner.load(set(doc, ['characterTypes', 0, 'posegraph', 'params', 'wg', 'default'], 0.7));
    const s = runner.state.getState();
    expect(s.sim).toBe(sim);
    expect(s.builds).toBe(1);
    expect(s.sim?.world.character('ann')?.coordinator.getParamTarget('wg')).toBeCloseTo(0.7, 6);
    // going back re-simulates from the edited document, since the run took a live change
    runner.seek(0);
    expect(runner.state.getState().builds).toBe(2);
    expect(runner.state.getState().sim?.world.character('ann')?.coordinator.getParam('wg')).toBeCloseTo(0.7, 6);
    runner.dispose();
  });

  it('does nothing for an edit the runtime never reads (a node moved in the graph editor)', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(5);
    const before = runner.state.getState();
    runner.load(set(doc, ['characterTypes', 0, 'posegraph', 'layout'], { gaze: { x: 10, y: 20 } }));
    runner.load(set(doc, ['title'], 'Renamed'));
    const after = runner.state.getState();
    expect(after.sim).toBe(before.sim);
    expect(after.builds).toBe(1);
    runner.dispose();
  });

  it('keeps the last valid scene running while the document has errors, and says which', () => {
    const runner = runnerOf();
    runner.open(doc);
    const sim = runner.state.getState().sim;
    runner.load(set(doc, ['characters', 1, 'type'], 'no-such-type'));
    const s = runner.state.getState();
    expect(s.sim).toBe(sim);
    expect(s.blocked.length).toBeGreaterThan(0);
    expect(s.blocked.some((d) => d.path[0] === 'characters' && d.path[1] === 1)).toBe(true);
    runner.load({ ...doc });
    expect(runner.state.getState().blocked).toEqual([]);
    runner.dispose();
  });

  it('scrubs back and forth to the same poses, replaying the recorded inputs', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(40);
    runner.startEvent('conversation');
    runner.step(200);
    const h240 = runner.state.getState().sim?.poseHash();
    expect(h240).toBe(freshHash(doc, 240, { id: 'conversation', at: 40 }));
    runner.seek(20);
    expect(runner.state.getState().frame).toBe(20);
    expect(runner.state.getState().sim?.poseHash()).toBe(freshHash(doc, 20));
    runner.seek(240);
    expect(runner.state.getState().sim?.poseHash()).toBe(h240);
    expect(runner.inputs()).toHaveLength(1);
    expect(runner.state.getState().maxFrame).toBe(240);
    runner.dispose();
  });

  it('drops the future of a run when an input is made after scrubbing back', () => {
    const runner = runnerOf();
    runner.open(doc);
    runner.step(100);
    runner.startEvent('conversation');
    runner.step(50);
    runner.seek(50);
    runner.startEvent('conversation');
    const s = runner.state.getState();
    expect(s.maxFrame).toBe(50);
    expect(runner.inputs().map((i) => i.frame)).toEqual([50]);
    runner.dispose();
  });

  it('resets to frame 0 with no inputs', () => {
    const runner = runnerOf();
    runner.open(doc);
    const h0 = runner.state.getState().sim?.poseHash();
    runner.step(12);
    runner.startEvent('conversation');
    runner.step(12);
    runner.reset();
    const s = runner.state.getState();
    expect([s.frame, s.maxFrame, runner.inputs().length]).toEqual([0, 0, 0]);
    expect(s.sim?.poseHash()).toBe(h0);
    runner.dispose();
  });

  it('re-simulates a long run in slices between page frames, and an edit meanwhile lands on the same frame', () => {
    const frames = manualFrames();
    let clock = 0;
    // every look at the clock costs 30 ms, so each slice of the catch-up runs out of budget at once
    const slow = { ...frames, now: () => (clock += 30) };
    const runner = runnerOf(slow);
    runner.open(doc);
    runner.step(120);
    const moved = set(doc, ['characters', 0, 'position'], [-2, 0, -1]);
    runner.load(moved);
    const s = runner.state.getState();
    expect(s.catchUp).toEqual({ target: 120 });
    expect(s.frame).toBeLessThan(120);
    expect(s.maxFrame).toBe(120);
    const again = set(moved, ['characters', 1, 'position'], [2, 0, 1]);
    for (let i = 0; i < 3; i++) frames.advance(16);
    runner.load(again);
    for (let i = 0; i < 200 && runner.state.getState().catchUp !== null; i++) frames.advance(16);
    const done = runner.state.getState();
    expect([done.catchUp, done.frame]).toEqual([null, 120]);
    expect(done.sim?.poseHash()).toBe(freshHash(again, 120));
    // the transport finishes a catch-up at once
    runner.load(moved);
    runner.step(1);
    expect(runner.state.getState().frame).toBe(121);
    expect(runner.state.getState().sim?.poseHash()).toBe(freshHash(moved, 121));
    runner.dispose();
  });

  it('plays by elapsed time times the speed, and stops when paused', () => {
    const frames = manualFrames();
    const runner = runnerOf(frames);
    runner.open(doc);
    runner.play();
    frames.advance(100);
    expect(runner.state.getState().frame).toBe(6);
    runner.setSpeed(0.5);
    frames.advance(100);
    expect(runner.state.getState().frame).toBe(9);
    runner.pause();
    frames.advance(100);
    expect(runner.state.getState().frame).toBe(9);
    expect(frames.pending).toBe(0);
    runner.dispose();
  });
});
