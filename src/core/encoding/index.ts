/** Encodings shared by every layer: base64 without atob or Buffer. */
export * from './base64.ts';
