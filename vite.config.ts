import { defineConfig } from 'vite';

/** Cross-origin isolation, so SharedArrayBuffer is available to the pose workers. */
const isolationHeaders = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

export default defineConfig({
  server: { port: 5173, strictPort: true, headers: isolationHeaders },
  preview: { port: 4173, strictPort: true, headers: isolationHeaders },
  build: {
    target: 'es2022',
    sourcemap: true,
    // Every page at the root: the demo, the character sheet, the navmesh worker page.
    rollupOptions: { input: { main: 'index.html', demo: 'demo.html', characters: 'characters.html', nav: 'nav.html', choreographers: 'choreographers.html', scene: 'scene.html' } },
  },
  worker: { format: 'es' },
});
