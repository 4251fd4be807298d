import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BodySpeech } from '../../../src/behavior/body/index.ts';
import { DEMO_LINE_SECONDS, DEMO_LINES, viewerDemoScene } from '../../../src/editor/viewer/demo-scene.ts';
import { lineAt, speechTranscript, type SpeakerSource } from '../../../src/editor/viewer/speech-lines.ts';
import type { SceneSimulation } from '../../../src/runtime/scene/index.ts';
import { exampleScene, runScene } from './fixtures.ts';

const speaker = (id: string, lines: BodySpeech[]): SpeakerSource => ({ id, speech: () => lines });

describe('lineAt', () => {
  const s = speaker('ann', [{ time: 1, text: 'hello', duration: 2 }, { time: 2, text: 'again', duration: 0.5 }]);

  it('is silent before the first line and after the last has run out', () => {
    expect(lineAt(s, 0.5)).toBeNull();
    expect(lineAt(s, 2.6)).toBeNull();
  });

  it('gives the newest line that has started, for its duration; a newer line cuts an older one short', () => {
    expect(lineAt(s, 1)?.text).toBe('hello');
    expect(lineAt(s, 1.9)?.text).toBe('hello');
    expect(lineAt(s, 2.2)?.text).toBe('again');
  });
});

describe('speech lines collected from the stage over time (the viewer demo scene)', () => {
  let sim: SceneSimulation;
  let speakers: SpeakerSource[];
  beforeAll(async () => {
    sim = (await runScene(viewerDemoScene(exampleScene('conversation')))).sim;
    speakers = sim.world.characters.map((c) => ({ id: c.id, speech: () => sim.character(c.id)!.body.speech() }));
  });
  afterAll(() => sim.dispose());

  it('start empty, then hold every line the tree says, in order, each by its speaker', () => {
    expect(speechTranscript(speakers)).toEqual([]);
    sim.step(60 * 15);
    const lines = speechTranscript(speakers);
    expect(lines.map((l) => l.text)).toEqual(DEMO_LINES.map((l) => l.text));
    expect(lines.map((l) => l.characterId)).toEqual(DEMO_LINES.map((l) => (l.actor === 'a' ? 'ann' : 'bob')));
    for (let k = 1; k < lines.length; k++) expect(lines[k].time).toBeGreaterThanOrEqual(lines[k - 1].time + DEMO_LINE_SECONDS - 1e-6);
    expect(lines.every((l) => l.duration === DEMO_LINE_SECONDS)).toBe(true);
  });

  it('show a line while it lasts and not after (what the bubbles show)', () => {
    const [first] = speechTranscript(speakers);
    const ann = speakers.find((s) => s.id === first.characterId)!;
    expect(lineAt(ann, first.time + 0.5)?.text).toBe(first.text);
    expect(lineAt(ann, first.time - 0.1)).toBeNull();
    const bob = speakers.find((s) => s.id !== first.characterId)!;
    expect(lineAt(bob, first.time + 0.5)).toBeNull();
  });
});
