/**
 * The behavior tree and event editor (issue 8, after Groot2): pure modules for the model
 * <-> canvas conversion, edits as change objects, the palette, the monitor's replay of the
 * scheduler's status log, and the React components on top of them.
 */
export * from './doc-change.ts';
export * from './tree-paths.ts';
export * from './tree-document.ts';
export * from './tree-edits.ts';
export * from './params-edits.ts';
export * from './event-edits.ts';
export * from './event-roles.ts';
export * from './node-summary.ts';
export * from './node-diagnostics.ts';
export * from './flow-types.ts';
export * from './tree-layout.ts';
export * from './tree-to-flow.ts';
export * from './flow-status.ts';
export * from './palette.ts';
export * from './port-input.ts';
export * from './inspector-model.ts';
export * from './drop-target.ts';
export * from './status-log.ts';
export * from './timeline-model.ts';
export * from './behavior-editor.tsx';
export * from './behavior-palette.tsx';
export * from './status-timeline.tsx';
export * from './actor-states.tsx';
