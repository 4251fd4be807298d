/** Retargeting clips between humanoid skeletons, and root-motion extraction. */
export { retargetClip, type RetargetOptions, type RetargetResult } from './retarget-clip.ts';
export { extractRootMotion, type RootMotionOptions, type RootMotionResult } from './root-motion.ts';
export { legMetrics, type LegMetrics } from './skeleton-metrics.ts';
export { AIM_CHILDREN } from './rest-alignment.ts';
