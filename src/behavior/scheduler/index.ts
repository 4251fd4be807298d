/** The behavior scheduler (DESIGN.md section 7): trees to actors, BehaviorProcesses, prioritized events, triggers. */
export * from './actor-task-runner.ts';
export * from './event.ts';
export * from './triggers.ts';
export * from './scheduler.ts';
