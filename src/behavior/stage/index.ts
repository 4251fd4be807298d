/** The stage (issue 6): scheduler, actors and smart objects wired together; UseAffordance to the object world. */
export * from './affordances.ts';
export * from './stage.ts';
export * from './conditions.ts';
