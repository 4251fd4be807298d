/**
 * Project files (a scene and its assets in a zip), local-only asset references, and share
 * links: a link up to 8 KB, a file past it (editor/link-too-long), and a warning that names
 * the local-only assets a link cannot carry (editor/local-assets).
 */
import { unzipSync, zipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { decodeSceneLink } from '../../../src/runtime/links/index.ts';
import {
  MAX_SHARE_LINK_BYTES, applyChange, localAssetNames, localAssetRefs, openFile, openProject, openText, saveProject, serializeScene, shareScene,
} from '../../../src/editor/document/index.ts';
import { exampleDoc, makeValidation } from './fixtures.ts';

const validation = makeValidation();
const bytesOf = (s: string) => new TextEncoder().encode(s);
/** The conversation scene with a character type description naming local assets. */
function withLocalAssets() {
  let doc: unknown = exampleDoc('conversation', validation);
  doc = applyChange(doc, { op: 'set', path: ['description'], value: 'asset:robot.glb' });
  doc = applyChange(doc, { op: 'set', path: ['title'], value: 'blob:http://localhost/123' });
  return doc as ReturnType<typeof exampleDoc>;
}

describe('localAssetRefs', () => {
  it('finds asset: and blob: strings anywhere, with their paths', () => {
    const refs = localAssetRefs({ a: ['x', 'asset:walk.bvh', { b: 'blob:http://h/1' }], c: 'asset:', d: 'https://x/asset:no', e: 3 });
    expect(refs).toEqual([
      { url: 'asset:walk.bvh', name: 'walk.bvh', path: ['a', 1] },
      { url: 'blob:http://h/1', name: 'blob:http://h/1', path: ['a', 2, 'b'] },
    ]);
    expect(localAssetNames({ a: 'asset:x', b: ['asset:x', 'asset:y'] })).toEqual(['x', 'y']);
    expect(localAssetRefs(exampleDoc('plaza', validation))).toEqual([]);
  });
});

describe('project files', () => {
  const assets = new Map([['robot.glb', new Uint8Array([1, 2, 3, 250])], ['clips/walk.bvh', bytesOf('HIERARCHY')]]);

  it('round-trip a scene and its assets', () => {
    const doc = withLocalAssets();
    const bytes = saveProject(doc, assets);
    const entries = unzipSync(bytes);
    expect(Object.keys(entries).sort()).toEqual(['assets/clips/walk.bvh', 'assets/robot.glb', 'scene.json']);
    expect(new TextDecoder().decode(entries['scene.json'])).toBe(serializeScene(doc));
    const r = openProject(bytes, validation, 'robot.zip');
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc).toEqual(doc);
    expect(r.name).toBe('robot.zip');
    expect(r.assets).toEqual(assets);
    expect(saveProject(doc, assets)).toEqual(bytes);
  });

  it('refuse a file that is not a zip, or a zip without scene.json (editor/project-file)', () => {
    for (const bytes of [bytesOf('not a zip at all'), new Uint8Array(0), zipSync({ 'assets/x.glb': new Uint8Array([1]) })]) {
      const r = openProject(bytes, validation);
      expect(r.ok).toBe(false);
      expect(r.diagnostics.map((d) => d.code)).toEqual(['editor/project-file']);
    }
  });

  it('refuse an unsafe asset name, on save and on open', () => {
    expect(() => saveProject(exampleDoc('conversation', validation), new Map([['../evil', new Uint8Array(1)]]))).toThrow(/^\[editor\]/);
    const zip = zipSync({ 'scene.json': bytesOf(serializeScene(exampleDoc('conversation', validation))), 'assets/a/../../b': new Uint8Array(1) });
    const r = openProject(zip, validation);
    expect(r.ok).toBe(false);
    expect(r.diagnostics[0].code).toBe('editor/project-file');
  });

  it('open scene.json as a scene file: not JSON or not a scene opens nothing', () => {
    const notJson = openProject(zipSync({ 'scene.json': bytesOf('{') }), validation);
    expect(notJson.diagnostics.map((d) => d.code)).toEqual(['editor/not-json']);
    const notScene = openProject(zipSync({ 'scene.json': bytesOf('{"kind": "posegraph"}') }), validation);
    expect(notScene.diagnostics.map((d) => d.code)).toEqual(['editor/not-a-scene']);
  });

  it('openFile takes either a project or scene text', () => {
    const doc = exampleDoc('theatre', validation);
    const fromZip = openFile(saveProject(doc, assets), 'p.zip', validation);
    expect(fromZip.ok && fromZip.assets.size).toBe(2);
    const fromText = openFile(bytesOf(serializeScene(doc)), 'theatre.json', validation);
    expect(fromText.ok && fromText.doc).toEqual(doc);
    expect(fromText.ok && fromText.assets.size).toBe(0);
    expect(openFile(new Uint8Array([0xff, 0xfe, 0x00]), 'x.bin', validation).diagnostics[0].code).toBe('editor/not-json');
  });
});

describe('shareScene', () => {
  const base = 'https://adapt.example/scene.html?x=1#old';

  it('makes a link at most 8 KB that opens as the same scene', () => {
    const doc = exampleDoc('conversation', validation);
    const r = shareScene(doc, base);
    expect(r.kind).toBe('link');
    if (r.kind !== 'link') return;
    expect(r.url.startsWith('https://adapt.example/scene.html?x=1#scene=1.')).toBe(true);
    expect(r.bytes).toBe(r.url.length);
    expect(r.bytes).toBeLessThanOrEqual(MAX_SHARE_LINK_BYTES);
    expect(r.diagnostics).toEqual([]);
    const decoded = decodeSceneLink(new URL(r.url).hash);
    expect(decoded.ok).toBe(true);
    if (!decoded.ok) return;
    const opened = openText(decoded.text, 'link', validation);
    expect(opened.ok && opened.doc).toEqual(doc);
  });

  it('offers a file past 8 KB (editor/link-too-long, a note)', () => {
    const doc = exampleDoc('conversation', validation);
    // an incompressible description makes the link long
    let seed = 1;
    const noise = Array.from({ length: 9000 }, () => { seed = (seed * 16807) % 2147483647; return String.fromCharCode(33 + (seed % 90)); }).join('');
    const big = applyChange(doc, { op: 'set', path: ['description'], value: noise.slice(0, 8000) });
    const r = shareScene(big, base);
    expect(r.kind).toBe('file');
    if (r.kind !== 'file') return;
    expect(r.reason.code).toBe('editor/link-too-long');
    expect(r.reason.severity).toBe('info');
    expect(shareScene(doc, base, { maxLinkBytes: 100 }).kind).toBe('file');
  });

  it('still makes the link for a scene with local-only assets, with a warning naming them (editor/local-assets)', () => {
    const r = shareScene(withLocalAssets(), base);
    expect(r.kind).toBe('link');
    expect(r.diagnostics).toHaveLength(1);
    const [w] = r.diagnostics;
    expect(w.code).toBe('editor/local-assets');
    expect(w.severity).toBe('warning');
    expect(w.message).toContain('robot.glb');
    expect(w.message).toContain('blob:http://localhost/123');
  });
});
