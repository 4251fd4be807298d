/**
 * Share links: a whole scene in the URL hash as `scene=1.<data>`, where `<data>` is the
 * unpadded base64url of the raw-deflated (fflate, level 9) UTF-8 scene JSON. A link is data
 * only: decoding parses JSON and never evaluates anything.
 */
import { deflateSync } from 'fflate';
import { base64UrlLength, decodeBase64Url, encodeBase64Url } from './base64url.ts';
import { inflateCapped } from './inflate-capped.ts';
import { linkFailure, parseSceneBytes, type LinkResult } from './link-result.ts';

/** The format version written after `scene=`; the only one decoded. */
export const LINK_FORMAT_VERSION = 1;

/** The largest scene a link may carry, in decompressed UTF-8 bytes. */
export const MAX_SCENE_BYTES = 5 * 1024 * 1024;

/**
 * The longest `<data>` a link may have: deflate stores incompressible input with 5 bytes of
 * overhead per 65535-byte block, so no MAX_SCENE_BYTES scene deflates to more than this.
 */
const MAX_DATA_CHARS = base64UrlLength(MAX_SCENE_BYTES + 5 * Math.ceil(MAX_SCENE_BYTES / 65535) + 16);

const FORMAT = /^(\d+)\.([\s\S]*)$/;

/**
 * Encodes scene JSON text as the hash fragment text `scene=1.<data>` (no leading `#`).
 * Throws a RangeError when the text's UTF-8 is over MAX_SCENE_BYTES.
 */
export function encodeSceneLink(json: string): string {
  const bytes = new TextEncoder().encode(json);
  if (bytes.length > MAX_SCENE_BYTES) {
    throw new RangeError(`[links] the scene is ${bytes.length} bytes; a link holds at most ${MAX_SCENE_BYTES}`);
  }
  return `scene=${LINK_FORMAT_VERSION}.${encodeBase64Url(deflateSync(bytes, { level: 9 }))}`;
}

/** The share URL `${base}#scene=1.<data>`; any hash already on `base` is replaced. */
export function sceneLinkUrl(base: string, json: string): string {
  const hash = base.indexOf('#');
  return `${hash < 0 ? base : base.slice(0, hash)}#${encodeSceneLink(json)}`;
}

/** The value of the `scene=` parameter of a hash (`#a=b&scene=...` or `scene=...`), if any. */
export function sceneParam(hash: string): string | undefined {
  const params = (hash.startsWith('#') ? hash.slice(1) : hash).split('&');
  for (let i = 0; i < params.length; i++) {
    if (params[i].startsWith('scene=')) return params[i].slice('scene='.length);
  }
  return undefined;
}

/**
 * Decodes a share link's hash (`#scene=...`, `scene=...`, or a hash with other `&`-separated
 * parameters). Refusals: `link/format`, `link/encoding`, `link/inflate`, `link/too-large`
 * (inflation stops as soon as the output passes MAX_SCENE_BYTES), `link/json`.
 */
export function decodeSceneLink(hash: string): LinkResult {
  const param = sceneParam(hash);
  if (param === undefined) return linkFailure('link/format', 'The link has no scene= parameter.');
  const match = FORMAT.exec(param);
  if (match === null) {
    return linkFailure('link/format', 'The scene= parameter does not start with a format version ("1.").');
  }
  if (match[1] !== String(LINK_FORMAT_VERSION)) {
    return linkFailure('link/format',
      `The link has format version ${match[1]}; this version of adapt-web reads version ${LINK_FORMAT_VERSION}.`);
  }
  const data = match[2];
  if (data.length > MAX_DATA_CHARS) {
    return linkFailure('link/too-large', `The link data is ${data.length} characters, more than a ${MAX_SCENE_BYTES}-byte scene needs.`);
  }
  const compressed = decodeBase64Url(data);
  if (compressed === undefined) {
    return linkFailure('link/encoding', 'The link data is not unpadded base64url (A-Z a-z 0-9 - _, no =).');
  }
  const inflated = inflateCapped(compressed, MAX_SCENE_BYTES);
  if (!inflated.ok) {
    return inflated.reason === 'too-large'
      ? linkFailure('link/too-large', `The scene is larger than ${MAX_SCENE_BYTES} bytes.`)
      : linkFailure('link/inflate', `The link data does not inflate: ${inflated.message}`);
  }
  return parseSceneBytes(inflated.bytes);
}
