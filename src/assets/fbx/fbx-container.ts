/**
 * A check of the FBX container before FBXLoader reads it: FBXLoader builds whatever it
 * finds, so a file cut short would import half a rig without a word. Binary FBX: the
 * top-level records are walked by their end offsets up to the null record that closes the
 * list; ASCII FBX: every `{` must be closed. No three.js; allocates nothing per byte.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';

const BINARY_MAGIC = 'Kaydara FBX Binary  \0';

/** True when the bytes start with the binary FBX magic (or are cut inside it, after `Kaydara `). */
export function isBinaryFbx(bytes: Uint8Array): boolean {
  const n = Math.min(bytes.length, BINARY_MAGIC.length);
  if (n < 8) return false;
  for (let i = 0; i < n; i++) if (bytes[i] !== BINARY_MAGIC.charCodeAt(i)) return false;
  return true;
}

function recordName(bytes: Uint8Array, at: number, length: number): string {
  let s = '';
  for (let i = 0; i < length && at + i < bytes.length; i++) s += String.fromCharCode(bytes[at + i]);
  return s;
}

/** The binary check: each top-level record ends inside the file, the list ends with a null record. */
function checkBinary(bytes: Uint8Array, name: string): Diagnostic | null {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 27) return diagnostic('fbx/truncated', [], `${name} ends at byte ${bytes.length}, inside its 27-byte binary header.`);
  const version = view.getUint32(23, true);
  const wide = version >= 7500;
  const header = wide ? 25 : 13;
  let at = 27;
  for (;;) {
    if (at + header > bytes.length) return diagnostic('fbx/truncated', [], `${name} (binary FBX ${version}) ends at byte ${bytes.length}, before the null record that closes its top-level list: cut short.`);
    const end = wide ? Number(view.getBigUint64(at, true)) : view.getUint32(at, true);
    const nameLength = bytes[at + header - 1];
    if (end === 0) return null;
    const label = recordName(bytes, at + header, nameLength);
    if (end > bytes.length || end <= at) {
      return diagnostic('fbx/truncated', [], `${name} (binary FBX ${version}) ends at byte ${bytes.length}, but its record "${label}" runs to byte ${end}: cut short.`);
    }
    at = end;
  }
}

/** The ASCII check: braces outside quoted strings and comments balance. */
function checkAscii(bytes: Uint8Array, name: string): Diagnostic | null {
  let depth = 0, quoted = false, comment = false, line = 1;
  for (let i = 0; i < bytes.length; i++) {
    const c = bytes[i];
    if (c === 10) { line++; comment = false; continue; }
    if (comment) continue;
    if (c === 34) quoted = !quoted;
    else if (quoted) continue;
    else if (c === 59) comment = true;
    else if (c === 123) depth++;
    else if (c === 125) {
      depth--;
      if (depth < 0) return diagnostic('fbx/truncated', ['line', line], `${name} closes a block it never opened at line ${line}.`);
    }
  }
  if (depth > 0) return diagnostic('fbx/truncated', ['line', line], `${name} ends at line ${line} inside ${depth} open block(s): cut short.`);
  return null;
}

/** `fbx/truncated` where the file is cut short (or its ASCII braces do not balance), else null. */
export function checkFbxContainer(bytes: Uint8Array, name: string): Diagnostic | null {
  return isBinaryFbx(bytes) ? checkBinary(bytes, name) : checkAscii(bytes, name);
}
