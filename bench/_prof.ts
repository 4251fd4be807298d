import { createOurs, makeClips } from './blend.ts';
import { createReferenceHumanoid } from '../src/core/skeleton/index.ts';
const sk = createReferenceHumanoid();
const clips = makeClips(sk);
const o = createOurs(sk, clips, 1000);
for (let f = 0; f < 100; f++) o.frame();
const t0 = performance.now();
for (let f = 0; f < 300; f++) o.frame();
console.log(((performance.now() - t0) / 300 / 1000 * 1000).toFixed(2), 'us/char');
