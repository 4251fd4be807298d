/**
 * Allocations of the physical reaction: the idle pass-through allocates nothing in the
 * project's code; during a reaction (after the impact frame, which builds the Rapier world)
 * the project's code allocates nothing either (Rapier's bindings do, about 50 KB a frame
 * with four substeps: every body read and every step makes wrapper objects), measured and
 * printed.
 */
import { expect, test } from 'vitest';
import { sampleAllocations, type AllocationSite } from '../../helpers/allocation.ts';
import { hit, makeReactionRig, type ReactionRig } from './rig.ts';

function isRapierCall(s: AllocationSite): boolean {
  return s.url.endsWith('/ragdoll-sim.ts') && (s.functionName === 'read' || s.functionName === 'step');
}

/** The cleanest of three measured windows (the optimizing compiler may lag on a loaded machine). */
async function measure(rig: ReactionRig, frames: number, before?: () => void): Promise<{ ours: AllocationSite[]; ourBytes: number; all: AllocationSite[] }> {
  let best = { ours: [] as AllocationSite[], ourBytes: Infinity, all: [] as AllocationSite[] };
  for (let w = 0; w < 3 && best.ourBytes > 0; w++) {
    before?.();
    const sites = await sampleAllocations(() => {
      for (let i = 0; i < frames; i++) rig.step();
    }, 128);
    // RagdollSim.read and .step only call into Rapier (body.translation / rotation, world.step),
    // whose wrappers V8 inlines there: their allocations are the bindings', counted apart.
    const ours = sites.filter((s) => s.url.includes('/src/') && !isRapierCall(s));
    const ourBytes = ours.reduce((sum, s) => sum + s.bytes, 0);
    if (ourBytes < best.ourBytes) best = { ours, ourBytes, all: sites };
  }
  return best;
}

test('idle, the physical reaction passes its input through without allocating', async () => {
  const rig = await makeReactionRig({ mode: 'fullBody' });
  for (let i = 0; i < 3000; i++) rig.step(); // warm up the JIT
  const frames = 20_000;
  const m = await measure(rig, frames);
  console.log(`[physicalReaction allocation] idle: ${m.ourBytes} bytes sampled in src/ over ${frames} frames`);
  expect(m.ourBytes, JSON.stringify(m.ours, null, 1)).toBeLessThan(frames);
}, 60_000);

test('reacting, only Rapier\'s bindings allocate (measured)', async () => {
  const rig = await makeReactionRig({ mode: 'fullBody', recoverTime: 10 });
  // Warm the reaction path up: a few reactions run to their end.
  for (let k = 0; k < 6; k++) {
    for (let i = 0; i < 10; i++) rig.step();
    hit(rig, 'chest', [0, 0, -40]);
    for (let i = 0; i < 700; i++) rig.step();
  }
  const frames = 200;
  const m = await measure(rig, frames, () => {
    hit(rig, 'chest', [0, 0, -40]);
    rig.step(); // the impact frame builds the world (allocates by design)
    rig.step();
  });
  const rapierBytes = m.all.filter((s) => s.url.includes('rapier') || isRapierCall(s)).reduce((sum, s) => sum + s.bytes, 0);
  console.log(`[physicalReaction allocation] reacting: ${m.ourBytes} bytes sampled in src/ and ${rapierBytes} in Rapier's bindings over ${frames} frames (${(rapierBytes / frames).toFixed(0)} bytes/frame)`);
  expect(rig.coordinator.status('react')).not.toBe('idle');
  expect(m.ourBytes, JSON.stringify(m.ours, null, 1)).toBeLessThan(frames);
}, 60_000);
