/**
 * The HIERARCHY section of a BVH file: ROOT / JOINT / End Site blocks with OFFSET and
 * CHANNELS, parsed by recursive descent over line-aware tokens. The recursion depth is
 * capped (MAX_BVH_DEPTH), as is the joint count, so no input can overflow the stack or run
 * away. Import-time code: allocates.
 */
import { diagnostic, type Diagnostic, type DiagnosticCode } from '../../core/diagnostics/index.ts';
import { BVH_CHANNEL_NAMES, type BvhChannel, type BvhNode } from './bvh-document.ts';
import { parseStrictNumber, tokenizeLine } from './bvh-text.ts';

/** Deepest nesting of ROOT / JOINT / End Site blocks accepted (a ROOT is depth 1). */
export const MAX_BVH_DEPTH = 256;
/** Most nodes (joints and End Sites) accepted; SkeletonDef parents are 16-bit. */
export const MAX_BVH_NODES = 8192;

interface Token {
  readonly s: string;
  readonly line: number;
}

interface MutableNode {
  name: string;
  parent: number;
  offset: [number, number, number] | null;
  channels: BvhChannel[] | null;
  firstChannel: number;
  isEndSite: boolean;
  line: number;
}

/** What {@link parseHierarchy} gives: the nodes and the index of the MOTION line, or why not. */
export type HierarchyResult =
  | { readonly ok: true; readonly nodes: BvhNode[]; readonly nChannels: number; readonly motionLineIndex: number }
  | { readonly ok: false; readonly diagnostic: Diagnostic };

const CHANNEL_BY_NAME = new Map<string, BvhChannel>(
  BVH_CHANNEL_NAMES.map((n, i) => [n.toLowerCase(), i as BvhChannel]),
);

class Parser {
  pos = 0;
  nChannels = 0;
  readonly nodes: MutableNode[] = [];
  error: Diagnostic | null = null;

  constructor(private readonly tokens: readonly Token[], private readonly endLine: number) {}

  fail(code: DiagnosticCode, line: number, message: string): false {
    this.error = diagnostic(code, ['line', line], message);
    return false;
  }

  next(): Token | undefined {
    return this.tokens[this.pos++];
  }

  truncated(what: string): false {
    return this.fail('bvh/truncated', this.endLine, `The hierarchy ends (line ${this.endLine}) while ${what}.`);
  }

  expectWord(word: string, what: string): boolean {
    const t = this.next();
    if (t === undefined) return this.truncated(`expecting "${word}" ${what}`);
    if (t.s.toLowerCase() !== word.toLowerCase()) return this.fail('bvh/syntax', t.line, `Expected "${word}" ${what} on line ${t.line}, found "${t.s}".`);
    return true;
  }

  readNumber(what: string): number | null {
    const t = this.next();
    if (t === undefined) { this.truncated(`reading ${what}`); return null; }
    const v = parseStrictNumber(t.s);
    if (v === null) { this.fail('bvh/not-a-number', t.line, `${what} on line ${t.line} is "${t.s}", not a number.`); return null; }
    return v;
  }

  /** A ROOT or JOINT: the keyword was consumed at `keyword`; its name is the rest of that line. */
  parseJoint(keyword: Token, parent: number, depth: number): boolean {
    const nameParts: string[] = [];
    while (this.pos < this.tokens.length && this.tokens[this.pos].line === keyword.line && this.tokens[this.pos].s !== '{') {
      nameParts.push(this.tokens[this.pos++].s);
    }
    if (nameParts.length === 0) return this.fail('bvh/syntax', keyword.line, `${keyword.s} on line ${keyword.line} has no name.`);
    const name = nameParts.join(' ');
    const index = this.push({ name, parent, offset: null, channels: null, firstChannel: this.nChannels, isEndSite: false, line: keyword.line }, depth);
    if (index < 0) return false;
    if (!this.expectWord('{', `after ${keyword.s} ${name}`)) return false;
    const node = this.nodes[index];
    for (;;) {
      const t = this.next();
      if (t === undefined) return this.truncated(`inside joint "${name}"`);
      const word = t.s.toLowerCase();
      if (word === '}') break;
      if (word === 'offset') {
        if (node.offset !== null) return this.fail('bvh/syntax', t.line, `Joint "${name}" has a second OFFSET on line ${t.line}.`);
        const offset = this.readOffset(name);
        if (offset === null) return false;
        node.offset = offset;
      } else if (word === 'channels') {
        if (node.channels !== null) return this.fail('bvh/syntax', t.line, `Joint "${name}" has a second CHANNELS on line ${t.line}.`);
        node.firstChannel = this.nChannels;
        const channels = this.readChannels(name, t.line);
        if (channels === null) return false;
        node.channels = channels;
        this.nChannels += channels.length;
      } else if (word === 'joint') {
        if (!this.parseJoint(t, index, depth + 1)) return false;
      } else if (word === 'end') {
        if (!this.parseEndSite(t, index, depth + 1)) return false;
      } else {
        return this.fail('bvh/syntax', t.line, `Unexpected "${t.s}" on line ${t.line} inside joint "${name}".`);
      }
    }
    if (node.offset === null) return this.fail('bvh/syntax', keyword.line, `Joint "${name}" (line ${keyword.line}) has no OFFSET.`);
    if (node.channels === null) node.channels = [];
    return true;
  }

  parseEndSite(keyword: Token, parent: number, depth: number): boolean {
    if (!this.expectWord('Site', 'after "End"')) return false;
    const index = this.push({
      name: `${this.nodes[parent].name}_end`, parent, offset: null, channels: [], firstChannel: this.nChannels, isEndSite: true, line: keyword.line,
    }, depth);
    if (index < 0) return false;
    if (!this.expectWord('{', 'after End Site')) return false;
    for (;;) {
      const t = this.next();
      if (t === undefined) return this.truncated('inside an End Site');
      const word = t.s.toLowerCase();
      if (word === '}') break;
      if (word !== 'offset' || this.nodes[index].offset !== null) {
        return this.fail('bvh/syntax', t.line, `Unexpected "${t.s}" on line ${t.line} inside an End Site (it holds one OFFSET).`);
      }
      const offset = this.readOffset('End Site');
      if (offset === null) return false;
      this.nodes[index].offset = offset;
    }
    if (this.nodes[index].offset === null) return this.fail('bvh/syntax', keyword.line, `The End Site on line ${keyword.line} has no OFFSET.`);
    return true;
  }

  push(node: MutableNode, depth: number): number {
    if (depth > MAX_BVH_DEPTH) {
      this.fail('bvh/too-deep', node.line, `Joints nest deeper than ${MAX_BVH_DEPTH} levels (line ${node.line}).`);
      return -1;
    }
    if (this.nodes.length >= MAX_BVH_NODES) {
      this.fail('bvh/too-many-joints', node.line, `The hierarchy has more than ${MAX_BVH_NODES} joints and End Sites.`);
      return -1;
    }
    this.nodes.push(node);
    return this.nodes.length - 1;
  }

  readOffset(owner: string): [number, number, number] | null {
    const x = this.readNumber(`The OFFSET of "${owner}"`);
    if (x === null) return null;
    const y = this.readNumber(`The OFFSET of "${owner}"`);
    if (y === null) return null;
    const z = this.readNumber(`The OFFSET of "${owner}"`);
    if (z === null) return null;
    return [x, y, z];
  }

  readChannels(owner: string, line: number): BvhChannel[] | null {
    const count = this.readNumber(`The CHANNELS count of "${owner}"`);
    if (count === null) return null;
    if (!Number.isInteger(count) || count < 0 || count > 6) {
      this.fail('bvh/syntax', line, `Joint "${owner}" declares ${count} channels on line ${line}; a joint has 0 to 6.`);
      return null;
    }
    const channels: BvhChannel[] = [];
    for (let i = 0; i < count; i++) {
      const t = this.next();
      if (t === undefined) { this.truncated(`reading the channels of "${owner}"`); return null; }
      const c = CHANNEL_BY_NAME.get(t.s.toLowerCase());
      if (c === undefined) {
        this.fail('bvh/unknown-channel', t.line, `Joint "${owner}" has channel "${t.s}" on line ${t.line}; known: ${BVH_CHANNEL_NAMES.join(', ')}.`);
        return null;
      }
      channels.push(c);
    }
    return channels;
  }
}

/**
 * Parses the HIERARCHY section from `lines` (the whole file, split). Stops at the first
 * problem and names it with a `bvh/...` code; `motionLineIndex` is the line holding MOTION,
 * or -1 when the text has none after the hierarchy (the caller reports it).
 */
export function parseHierarchy(lines: readonly string[]): HierarchyResult {
  const tokens: Token[] = [];
  let motionLineIndex = -1;
  for (let i = 0; i < lines.length; i++) {
    const words = tokenizeLine(lines[i]);
    if (words.length > 0 && words[0].toUpperCase() === 'MOTION') { motionLineIndex = i; break; }
    for (const s of words) tokens.push({ s, line: i + 1 });
  }
  const endLine = motionLineIndex >= 0 ? motionLineIndex + 1 : lines.length;
  const p = new Parser(tokens, endLine);
  const first = p.next();
  if (first === undefined || first.s.toUpperCase() !== 'HIERARCHY') {
    return { ok: false, diagnostic: diagnostic('bvh/missing-hierarchy', ['line', first?.line ?? 1], 'The text does not start with HIERARCHY: it is not a BVH file.') };
  }
  for (;;) {
    const t = p.next();
    if (t === undefined) break;
    if (t.s.toUpperCase() !== 'ROOT') {
      p.fail('bvh/syntax', t.line, `Expected ROOT or MOTION on line ${t.line}, found "${t.s}".`);
      break;
    }
    if (!p.parseJoint(t, -1, 1)) break;
  }
  if (p.error) return { ok: false, diagnostic: p.error };
  if (p.nodes.length === 0) return { ok: false, diagnostic: diagnostic('bvh/syntax', ['line', endLine], 'The hierarchy has no ROOT joint.') };
  const nodes: BvhNode[] = p.nodes.map((n) => ({
    name: n.name, parent: n.parent, offset: n.offset ?? [0, 0, 0], channels: n.channels ?? [],
    firstChannel: n.firstChannel, isEndSite: n.isEndSite, line: n.line,
  }));
  return { ok: true, nodes, nChannels: p.nChannels, motionLineIndex };
}
