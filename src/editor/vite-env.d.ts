/**
 * Vite's client types, so that TypeScript accepts the stylesheet imports of the components
 * here (`import './pose-graph-editor.css'`): Vite bundles them, TypeScript only needs to
 * know the modules exist.
 */
/// <reference types="vite/client" />
