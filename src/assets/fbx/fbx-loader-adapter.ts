/**
 * The one place three.js is used by import: three.js's FBXLoader parses the FBX (binary or
 * ASCII, 7.x) into a three.js scene, which is read out at once into plain data (fbx-scene.ts).
 *
 * Runs in Node without a DOM: FBXLoader builds textures through an image loader that needs
 * `document`, so every texture goes through a stub loader registered on the loading manager
 * for every extension (the loader asks the manager first); it returns an empty Texture and
 * releases the blob URL FBXLoader made for an embedded image. Cameras without an aspect
 * ratio read `window` and fail in Node; the failure comes back as a message.
 */
import { LoadingManager, Texture, type Bone, type Object3D, type SkinnedMesh } from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import type { FbxClip, FbxNode, FbxSceneResult, FbxTrack } from './fbx-scene.ts';

/** A texture loader that loads nothing: FBXLoader calls `path`, `setPath` and `load`. */
class NoTextureLoader {
  path: string | undefined = '';
  count = 0;

  setPath(path: string | undefined): this {
    this.path = path;
    return this;
  }

  load(url: string): Texture {
    this.count++;
    if (typeof url === 'string' && url.startsWith('blob:')) URL.revokeObjectURL(url);
    return new Texture();
  }
}

const PATHS: Record<string, FbxTrack['path'] | undefined> = { position: 'translation', quaternion: 'rotation', scale: 'scale' };

/** The nodes to keep: bones and their ancestors, in traversal (parents-first) order. */
function keptNodes(root: Object3D): Object3D[] {
  const keep = new Set<Object3D>();
  root.traverse((o) => {
    if (!(o as Bone).isBone) return;
    for (let p: Object3D | null = o; p && !keep.has(p); p = p.parent) keep.add(p);
  });
  const out: Object3D[] = [];
  root.traverse((o) => { if (keep.has(o)) out.push(o); });
  return out;
}

/** Parses `bytes` with FBXLoader and reads out the scene. Never throws. */
export function readFbxScene(bytes: Uint8Array): FbxSceneResult {
  const textures = new NoTextureLoader();
  const manager = new LoadingManager();
  manager.addHandler(/./, textures as unknown as Parameters<LoadingManager['addHandler']>[1]);
  let root: Object3D & { animations: { name: string; tracks: { name: string; times: ArrayLike<number>; values: ArrayLike<number> }[] }[] };
  try {
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    root = new FBXLoader(manager).parse(buffer, '') as typeof root;
  } catch (e) {
    return { ok: false, message: e instanceof Error ? e.message : String(e) };
  }
  const objects = keptNodes(root);
  const index = new Map<Object3D, number>();
  const nodes: FbxNode[] = objects.map((o, i) => {
    index.set(o, i);
    return {
      name: o.name, parent: o.parent ? (index.get(o.parent) ?? -1) : -1, isBone: (o as Bone).isBone === true,
      t: [o.position.x, o.position.y, o.position.z], r: [o.quaternion.x, o.quaternion.y, o.quaternion.z, o.quaternion.w], s: [o.scale.x, o.scale.y, o.scale.z],
    };
  });
  let skinJoints: number[] = [];
  root.traverse((o) => {
    const mesh = o as SkinnedMesh;
    if (!mesh.isSkinnedMesh || !mesh.skeleton) return;
    const joints = mesh.skeleton.bones.map((b) => index.get(b) ?? -1).filter((j) => j >= 0);
    if (joints.length > skinJoints.length) skinJoints = joints;
  });
  if (skinJoints.length === 0) skinJoints = nodes.flatMap((n, i) => (n.isBone ? [i] : []));
  const byName = new Map<string, number>();
  nodes.forEach((n, i) => { if (!byName.has(n.name)) byName.set(n.name, i); });
  let nSkippedTracks = 0;
  const clips: FbxClip[] = (root.animations ?? []).map((clip) => {
    const tracks: FbxTrack[] = [];
    for (const track of clip.tracks) {
      const dot = track.name.lastIndexOf('.');
      const node = byName.get(track.name.slice(0, dot));
      const path = PATHS[track.name.slice(dot + 1)];
      if (node === undefined || path === undefined) { nSkippedTracks++; continue; }
      tracks.push({ node, path, times: Float32Array.from(track.times), values: Float32Array.from(track.values) });
    }
    return { name: clip.name, tracks };
  });
  const usf = (root.userData as { unitScaleFactor?: unknown }).unitScaleFactor;
  return {
    ok: true,
    scene: { nodes, skinJoints, clips, unitScaleFactor: typeof usf === 'number' && Number.isFinite(usf) && usf > 0 ? usf : null, nTextures: textures.count, nSkippedTracks },
  };
}
