/** The diagnostic catalogue and the Diagnostic type shared by every layer. */
export * from './catalogue.ts';
