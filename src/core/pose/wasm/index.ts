/** The WebAssembly SIMD pose kernels and the pose arena they read (see wasm-pose-arena.ts). */
export * from './wasm-pose-arena.ts';
export * from './blend-poses-wasm.ts';
export type { WasmClip, WasmMatrices, WasmSkeleton } from './wasm-clip-skin.ts';
export { BLEND_WASM_BYTE_LENGTH, blendWasmBytes } from './blend-wasm-bytes.ts';
export { decodeBase64OrThrow as decodeBase64 } from '../../encoding/index.ts';
export { ADDITIVE_WASM_BYTE_LENGTH, additiveWasmBytes } from './additive-wasm-bytes.ts';
export * from './wasm-sampled-clip.ts';
