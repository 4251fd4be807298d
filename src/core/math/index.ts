/** Flat vec3 and quaternion math on typed arrays with offsets. Allocates: no. */
export * from './vec3.ts';
export * from './quat.ts';
export * from './mat4.ts';
