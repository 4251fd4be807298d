/** Share links (`#scene=1.<data>`) and scene URLs (`?scene=<url>`): the public API. */
export { LINK_FORMAT_VERSION, MAX_SCENE_BYTES, decodeSceneLink, encodeSceneLink, sceneLinkUrl, sceneParam } from './share-link.ts';
export { confirmRemoteAssets, fetchSceneText, sceneSourceFromLocation } from './scene-url.ts';
export type { FetchSceneOptions, RemoteAssetsDecision, SceneSource } from './scene-url.ts';
export type { LinkResult } from './link-result.ts';
export { inflateCapped, type InflateCappedResult } from './inflate-capped.ts';
export { decodeBase64Url, encodeBase64Url } from './base64url.ts';
