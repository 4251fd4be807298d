/**
 * What actors say, read from their bodies (a `say` leaf runs the Say capability, and the
 * Body records each line with its start and duration in simulated seconds, see
 * src/behavior/body): the line each character is saying at a time, for the speech bubbles,
 * and every line said so far in time order, for a transcript. Pure: runs in Node.
 */
import type { BodySpeech } from '../../behavior/body/index.ts';

/** A character whose lines can be read (a simulation character's body fits). */
export interface SpeakerSource {
  readonly id: string;
  speech(): readonly BodySpeech[];
}

/** A line said by a character. */
export interface SpeechLine extends BodySpeech {
  readonly characterId: string;
}

/**
 * The line `speaker` is saying at `time` (simulated seconds): the newest line that started at
 * or before it, while its duration lasts; a newer line cuts an older one short. Null when
 * silent. Allocates: no.
 */
export function lineAt(speaker: SpeakerSource, time: number): BodySpeech | null {
  const lines = speaker.speech();
  for (let k = lines.length - 1; k >= 0; k--) {
    const l = lines[k];
    if (l.time > time + 1e-9) continue;
    return time < l.time + l.duration ? l : null;
  }
  return null;
}

/** Every line the speakers have said so far, by start time (then speaker order). Allocates. */
export function speechTranscript(speakers: readonly SpeakerSource[]): SpeechLine[] {
  const out: SpeechLine[] = [];
  for (const s of speakers) for (const l of s.speech()) out.push({ characterId: s.id, time: l.time, text: l.text, duration: l.duration });
  return out.sort((a, b) => a.time - b.time);
}
