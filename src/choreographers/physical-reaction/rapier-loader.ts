/**
 * Loading Rapier: the deterministic cross-platform build, imported on demand and initialized
 * once (its WebAssembly is inlined as base64). Never a module singleton: the caller keeps
 * the module and hands it to createPhysicalReactionType.
 */
import type { RapierModule } from './ragdoll-sim.ts';

/** Imports and initializes Rapier; resolves to the ready module. */
export async function loadRapier(): Promise<RapierModule> {
  const rapier = await import('@dimforge/rapier3d-deterministic-compat');
  await rapier.init();
  return rapier;
}
