/** Inverse kinematics shared by choreographers and asset tools: the analytic two-bone solver. */
export * from './two-bone.ts';
