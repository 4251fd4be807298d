/** The gallery lists exactly the example scenes scripts/build-scenes.ts writes, with their titles. */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { exampleScenes } from '../../../src/runtime/scene/examples.ts';
import { GALLERY, galleryUrl } from '../../../src/editor/app/gallery.ts';

const read = (path: string): unknown => JSON.parse(readFileSync(path, 'utf8'));

describe('gallery', () => {
  it('lists every example scene, by the file name exampleScenes gives it, with its title', () => {
    const scenes = exampleScenes({
      characterType: read('public/assets/character-types/default.json'),
      trees: (ids) => ids.map((n) => read(`public/assets/behavior/trees/${n}.json`)),
      event: (name) => read(`public/assets/behavior/events/${name}.json`),
    });
    expect(GALLERY.map((g) => g.id).sort()).toEqual(Object.keys(scenes).sort());
    for (const g of GALLERY) {
      expect(g.title).toBe(scenes[g.id].title);
      expect((read(`public/${galleryUrl(g.id)}`) as { title?: string }).title).toBe(g.title);
    }
  });
});
