// Starts the TypeScript pose worker under Node when the sources run without a build
// (scripts, tests, benches): registers tsx in this thread, then loads the entry.
import { register } from 'tsx/esm/api';

register();
await import('./pose-worker.node.ts');
