// ESLint flat config. The import rules below enforce the layer direction of DESIGN.md section 1:
// core <- {choreographers, behavior, assets} <- viewer <- runtime <- editor.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

const three = { group: ['three', 'three/*'], message: 'Only src/viewer and above (and choreographer adapters) may import three.js.' };
const react = { group: ['react', 'react/*', 'react-dom', 'react-dom/*', '@xyflow/*', 'zustand', 'zustand/*'], message: 'Only src/editor imports React.' };
const recast = { group: ['@recast-navigation/*'], message: 'Only src/nav-recast imports recast-navigation-js; core has its own Navigator types.' };
const layer = (name) => ({ group: [`**/${name}`, `**/${name}/**`], message: `This layer may not import src/${name} (DESIGN.md section 1).` });

/** no-restricted-imports for one folder: the patterns it must not import. */
function restrict(files, patterns) {
  return { files, rules: { 'no-restricted-imports': ['error', { patterns }] } };
}

export default tseslint.config(
  { ignores: ['dist/**', 'node_modules/**', 'test-results/**', 'playwright-report/**', 'public/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { console: 'readonly', process: 'readonly', window: 'readonly', document: 'readonly', performance: 'readonly', URL: 'readonly', setTimeout: 'readonly', clearTimeout: 'readonly', requestAnimationFrame: 'readonly', globalThis: 'readonly' } },
    rules: {
      'max-lines': ['error', { max: 600, skipBlankLines: false, skipComments: false }],
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/consistent-type-imports': 'error',
    },
  },
  restrict(['src/core/**'], [three, react, recast, layer('choreographers'), layer('behavior'), layer('assets'), layer('nav-recast'), layer('viewer'), layer('runtime'), layer('editor')]),
  {
    files: ['src/core/**'],
    languageOptions: { globals: { window: 'off', document: 'off', requestAnimationFrame: 'off' } },
    rules: { 'no-restricted-globals': ['error', 'window', 'document', 'navigator', 'requestAnimationFrame', 'HTMLElement'] },
  },
  // Choreographers use three.js only inside an adapter that wraps an off-the-shelf three.js
  // controller (DESIGN.md section 5.7): folders named src/choreographers/three-*.
  {
    ...restrict(['src/choreographers/**'], [three, react, layer('behavior'), layer('assets'), layer('viewer'), layer('runtime'), layer('editor')]),
    ignores: ['src/choreographers/three-*/**'],
  },
  restrict(['src/choreographers/three-*/**'], [react, layer('behavior'), layer('assets'), layer('viewer'), layer('runtime'), layer('editor')]),
  restrict(['src/behavior/**'], [three, react, layer('choreographers'), layer('assets'), layer('viewer'), layer('runtime'), layer('editor')]),
  // Assets run in Node, workers and pages alike: three.js only in the FBX adapter, which wraps
  // three's FBXLoader (the one off-the-shelf parser we use).
  {
    ...restrict(['src/assets/**'], [three, react, layer('choreographers'), layer('behavior'), layer('viewer'), layer('runtime'), layer('editor')]),
    ignores: ['src/assets/fbx/fbx-loader-adapter.ts'],
  },
  restrict(['src/assets/fbx/fbx-loader-adapter.ts'], [react, layer('choreographers'), layer('behavior'), layer('viewer'), layer('runtime'), layer('editor')]),
  // The recast-navigation-js Navigator: imports core only (a sibling of assets).
  restrict(['src/nav-recast/**'], [three, react, layer('choreographers'), layer('behavior'), layer('assets'), layer('viewer'), layer('runtime'), layer('editor')]),
  restrict(['src/viewer/**'], [react, layer('runtime'), layer('editor')]),
  restrict(['src/runtime/**'], [react, layer('editor')]),
);
