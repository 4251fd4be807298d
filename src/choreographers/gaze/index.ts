/** The gaze choreographer. */
export * from './gaze-params.ts';
export * from './gaze.ts';
