import { readdirSync, readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { createStandardRegistry } from '../../../src/choreographers/index.ts';
import { validateScene } from '../../../src/core/scene/index.ts';

const DIR = 'public/assets/scenes/nav';

test('every navigation scenario scene validates and has an environment and walking characters', () => {
  const files = readdirSync(DIR).filter((f) => f.endsWith('.json'));
  expect(files.length).toBe(6);
  for (const f of files) {
    const v = validateScene(JSON.parse(readFileSync(`${DIR}/${f}`, 'utf8')), createStandardRegistry());
    expect(v.ok, f).toBe(true);
    if (!v.ok) continue;
    expect(v.scene.environment?.navigator).toBe('recast');
    expect(v.scene.characters.every((c) => (c.nav?.goals.length ?? 0) > 0)).toBe(true);
  }
});
