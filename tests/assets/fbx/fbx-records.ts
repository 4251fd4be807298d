/**
 * FBX as a tree of records, and its two encodings, for the test fixture generator: ASCII
 * FBX 7.4 (tab-indented text, as FBXLoader's TextParser reads it) and binary FBX 7.4
 * (32-bit end offsets, uncompressed arrays, a null record after every nested list, and the
 * usual footer). One tree, two files: the tests run the same rig through both parsers.
 */

/** One property of a record. `N` is an object name, written `"Class::name"` (ASCII) or `name\0\x01Class` (binary). */
export type FbxProp =
  | { readonly kind: 'L' | 'I' | 'D'; readonly value: number }
  | { readonly kind: 'S'; readonly value: string }
  | { readonly kind: 'N'; readonly cls: string; readonly name: string }
  | { readonly kind: 'd' | 'f' | 'i' | 'l'; readonly value: readonly number[] }
  | { readonly kind: 'R'; readonly value: Uint8Array };

/** A record: a name, its properties, and nested records (null: none, not even an empty list). */
export interface FbxRecord {
  readonly name: string;
  readonly props: readonly FbxProp[];
  readonly children: readonly FbxRecord[] | null;
}

/** Property builders. */
export const L = (value: number): FbxProp => ({ kind: 'L', value });
export const I = (value: number): FbxProp => ({ kind: 'I', value });
export const D = (value: number): FbxProp => ({ kind: 'D', value });
export const S = (value: string): FbxProp => ({ kind: 'S', value });
export const N = (cls: string, name: string): FbxProp => ({ kind: 'N', cls, name });
export const arrD = (value: readonly number[]): FbxProp => ({ kind: 'd', value });
export const arrF = (value: readonly number[]): FbxProp => ({ kind: 'f', value });
export const arrI = (value: readonly number[]): FbxProp => ({ kind: 'i', value });
export const arrL = (value: readonly number[]): FbxProp => ({ kind: 'l', value });

/** A record builder: `rec('Model', [L(1), N('Model', 'Hips'), S('LimbNode')], [...])`. */
export function rec(name: string, props: readonly FbxProp[] = [], children: readonly FbxRecord[] | null = null): FbxRecord {
  return { name, props, children };
}

/** A Properties70 entry: `P: "name", "type", "label", "flags", values...`. */
export function P(name: string, type: string, label: string, flags: string, ...values: FbxProp[]): FbxRecord {
  return rec('P', [S(name), S(type), S(label), S(flags), ...values]);
}

const num = (v: number): string => (Number.isInteger(v) ? String(v) : v.toPrecision(9).replace(/0+$/, '').replace(/\.$/, ''));

function asciiProp(p: FbxProp): string {
  switch (p.kind) {
    case 'L': case 'I': case 'D': return num(p.value);
    case 'S': return `"${p.value}"`;
    case 'N': return `"${p.cls}::${p.name}"`;
    default: throw new Error('[fbx-fixture] arrays and raw data are written on their own');
  }
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
  return btoa(s);
}

function asciiRecord(r: FbxRecord, depth: number, out: string[]): void {
  const tabs = '\t'.repeat(depth);
  const only = r.props.length === 1 ? r.props[0] : undefined;
  if (only && (only.kind === 'd' || only.kind === 'f' || only.kind === 'i' || only.kind === 'l')) {
    out.push(`${tabs}${r.name}: *${only.value.length} {`, `${tabs}\ta: ${only.value.map(num).join(',')}`, `${tabs}}`);
    return;
  }
  if (only && only.kind === 'R') {
    out.push(`${tabs}${r.name}: ,`, `${tabs}\t"${base64(only.value)}"`);
    return;
  }
  const props = r.props.map(asciiProp).join(',');
  if (r.children === null) { out.push(`${tabs}${r.name}: ${props}`); return; }
  out.push(`${tabs}${r.name}: ${props} {`);
  for (const c of r.children) asciiRecord(c, depth + 1, out);
  out.push(`${tabs}}`);
}

/** The ASCII FBX 7.4 text of the top-level records. */
export function toAsciiFbx(records: readonly FbxRecord[], comment: string): string {
  const out = ['; FBX 7.4.0 project file', `; ${comment}`, ''];
  for (const r of records) asciiRecord(r, 0, out);
  out.push('');
  return out.join('\n');
}

/** A growable little-endian byte writer. */
class Bytes {
  buf = new Uint8Array(1 << 16);
  view = new DataView(this.buf.buffer);
  length = 0;

  private room(n: number): void {
    if (this.length + n <= this.buf.length) return;
    const next = new Uint8Array(Math.max(this.buf.length * 2, this.length + n));
    next.set(this.buf);
    this.buf = next;
    this.view = new DataView(next.buffer);
  }

  u8(v: number): void { this.room(1); this.buf[this.length++] = v; }
  u32(v: number, at = -1): void { if (at >= 0) { this.view.setUint32(at, v, true); return; } this.room(4); this.view.setUint32(this.length, v, true); this.length += 4; }
  i32(v: number): void { this.room(4); this.view.setInt32(this.length, v, true); this.length += 4; }
  i64(v: number): void { this.room(8); this.view.setBigInt64(this.length, BigInt(v), true); this.length += 8; }
  f32(v: number): void { this.room(4); this.view.setFloat32(this.length, v, true); this.length += 4; }
  f64(v: number): void { this.room(8); this.view.setFloat64(this.length, v, true); this.length += 8; }
  raw(b: Uint8Array): void { this.room(b.length); this.buf.set(b, this.length); this.length += b.length; }
  text(s: string): void { this.raw(new TextEncoder().encode(s)); }
  zeros(n: number): void { this.room(n); this.buf.fill(0, this.length, this.length + n); this.length += n; }
}

function binaryProp(p: FbxProp, w: Bytes): void {
  const array = (code: string, values: readonly number[], width: number, put: (v: number) => void): void => {
    w.text(code); w.u32(values.length); w.u32(0); w.u32(values.length * width);
    for (const v of values) put(v);
  };
  switch (p.kind) {
    case 'L': w.text('L'); w.i64(p.value); return;
    case 'I': w.text('I'); w.i32(p.value); return;
    case 'D': w.text('D'); w.f64(p.value); return;
    case 'S': { const b = new TextEncoder().encode(p.value); w.text('S'); w.u32(b.length); w.raw(b); return; }
    case 'N': { const b = new TextEncoder().encode(`${p.name}\0\x01${p.cls}`); w.text('S'); w.u32(b.length); w.raw(b); return; }
    case 'R': w.text('R'); w.u32(p.value.length); w.raw(p.value); return;
    case 'd': array('d', p.value, 8, (v) => w.f64(v)); return;
    case 'f': array('f', p.value, 4, (v) => w.f32(v)); return;
    case 'i': array('i', p.value, 4, (v) => w.i32(v)); return;
    case 'l': array('l', p.value, 8, (v) => w.i64(v)); return;
  }
}

function binaryRecord(r: FbxRecord, w: Bytes): void {
  const start = w.length;
  w.u32(0); w.u32(r.props.length); w.u32(0);
  const name = new TextEncoder().encode(r.name);
  w.u8(name.length); w.raw(name);
  const propsStart = w.length;
  for (const p of r.props) binaryProp(p, w);
  w.u32(w.length - propsStart, start + 8);
  if (r.children !== null) {
    for (const c of r.children) binaryRecord(c, w);
    w.zeros(13);
  }
  w.u32(w.length, start);
}

/** The binary FBX 7.4 bytes of the top-level records. */
export function toBinaryFbx(records: readonly FbxRecord[]): Uint8Array {
  const w = new Bytes();
  w.text('Kaydara FBX Binary  \0'); w.u8(0x1a); w.u8(0); w.u32(7400);
  for (const r of records) binaryRecord(r, w);
  w.zeros(13);
  // the footer: an id, padding to 16 bytes, the version, zeros and the closing magic
  w.raw(Uint8Array.from([0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66, 0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e]));
  w.zeros(16 - (w.length % 16) || 16);
  w.zeros(4); w.u32(7400); w.zeros(120);
  w.raw(Uint8Array.from([0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e, 0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b]));
  return w.buf.slice(0, w.length);
}
