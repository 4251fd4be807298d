/** The coordinator: choreographer contract, registries, the message bus and the per-character runner. */
export * from './choreographer.ts';
export * from './pose-node-types.ts';
export * from './message-bus.ts';
export * from './plain-state.ts';
export * from './clip-event-message.ts';
export * from './coordinator-api.ts';
export * from './coordinator.ts';
export * from './bind-shared.ts';
export * from './standard-nodes/index.ts';
