/** Props attached to joints and thrown balls whose hits start events and physical reactions (issue 6). */
export * from './schema.ts';
export * from './props.ts';
export * from './ball.ts';
