import { defineConfig } from 'vite';

/**
 * `npm run build:lib`: the runtime as one ES module, dist/lib/adapt-web.js (its workers and
 * WebAssembly as files beside it), for pages with or without a build step. The type
 * declarations come from tsconfig.lib.json (dist/lib/types).
 */
export default defineConfig({
  // worker and WebAssembly files are found beside the module, wherever it is served from
  base: './',
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: 'dist/lib',
    emptyOutDir: true,
    sourcemap: true,
    lib: { entry: 'src/runtime/embed/index.ts', formats: ['es'], fileName: () => 'adapt-web.js' },
  },
  worker: { format: 'es' },
});
