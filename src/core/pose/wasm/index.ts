/** The WebAssembly SIMD blend kernel and the pose arena it reads (see wasm-pose-arena.ts). */
export * from './wasm-pose-arena.ts';
export * from './blend-poses-wasm.ts';
export { BLEND_WASM_BYTE_LENGTH, blendWasmBytes, decodeBase64 } from './blend-wasm-bytes.ts';
