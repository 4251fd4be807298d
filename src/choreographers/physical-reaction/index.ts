/** The physical reaction choreographer (a Rapier ragdoll) and its pass-through stand-in. */
export * from './params.ts';
export * from './physical-reaction.ts';
export { loadRapier } from './rapier-loader.ts';
export type { RapierModule, RagdollOptions } from './ragdoll-sim.ts';
export { liveRagdollWorlds } from './ragdoll-sim.ts';
export * from './unavailable.ts';
