import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

/**
 * `npm run build:examples`: builds this React page into dist/examples/react. `adapt-web`
 * resolves to the runtime's sources here; an app of your own would import the package (or
 * dist/lib/adapt-web.js).
 */
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  publicDir: false,
  resolve: { alias: { 'adapt-web': fileURLToPath(new URL('../../../src/runtime/embed/index.ts', import.meta.url)) } },
  build: { target: 'es2022', outDir: fileURLToPath(new URL('../../../dist/examples/react', import.meta.url)), emptyOutDir: true },
  worker: { format: 'es' },
});
