/** The character stack of DESIGN.md section 7: the Body (capabilities that return at once) and the Actor (the same as tasks). */
export * from './body.ts';
export * from './world-body.ts';
export * from './scripted-body.ts';
export * from './actor.ts';
