/** Ground height fields for leg IK and foot placement (flat plane, grid from triangles). */
export * from './height-field.ts';
