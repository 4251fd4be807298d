/**
 * The pose graph editor: pure modules (model <-> flow, connection rules, edits as change
 * objects, solo/mute and the effective graph, auto-layout, derive, copy/paste) and the React
 * components over them (`PoseGraphEditor`, `ParamSliders`, `mountPoseGraphDemo`).
 */
export * from './graph-change.ts';
export * from './editor-layout.ts';
export * from './node-ports.ts';
export * from './flow-ids.ts';
export * from './flow-types.ts';
export * from './diagnostics-map.ts';
export * from './to-flow.ts';
export * from './flow-to-graph.ts';
export * from './from-flow-edit.ts';
export * from './flow-merge.ts';
export * from './auto-layout.ts';
export * from './layout-edits.ts';
export * from './connection-rules.ts';
export * from './node-edits.ts';
export * from './edge-edits.ts';
export * from './param-edits.ts';
export * from './weight-text.ts';
export * from './palette.ts';
export * from './clipboard.ts';
export * from './effective-graph.ts';
export * from './derive-edit.ts';
export * from './demo-history.ts';
export * from './editor-actions.ts';
export { PoseGraphEditor, type PoseGraphEditorProps } from './pose-graph-editor.tsx';
export { ParamSliders, type ParamSlidersProps } from './param-sliders.tsx';
export { PosePalette, type PosePaletteProps } from './palette-panel.tsx';
export { PoseNode } from './pose-node.tsx';
export { WeightEdge } from './weight-edge.tsx';
export { mountPoseGraphDemo, type PoseGraphDemoHandle, type PoseGraphDemoOptions } from './mount-demo.tsx';
