/** The world: fixed-step loop, clocks, seeded random streams, the pose hash and the world itself. */
export * from './rng.ts';
export * from './clock.ts';
export * from './fixed-step.ts';
export * from './pose-hash.ts';
export * from './event-heap.ts';
export * from './world.ts';
