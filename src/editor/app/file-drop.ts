/**
 * Files given to the editor, by the Open button or dropped anywhere on the page: a scene
 * (.json) or a project (.zip) opens (or opens nothing and says why); a model or motion file
 * (glTF, GLB, VRM, BVH, FBX) goes to the import hook; anything else is tried as a scene, so
 * a file with the wrong name still opens and a wrong file is refused with its diagnostics.
 */
import type { EditorSession } from './editor-session.ts';

/** Extensions of files that are imported (assets) rather than opened (scenes). */
export const ASSET_EXTENSIONS: readonly string[] = ['.gltf', '.glb', '.vrm', '.bvh', '.fbx'];

/** Whether a file name is an asset to import. */
export function isAssetFile(name: string): boolean {
  const lower = name.toLowerCase();
  return ASSET_EXTENSIONS.some((ext) => lower.endsWith(ext));
}

/** Opens or imports one file. Resolves to whether a document opened. */
export async function takeFile(session: EditorSession, file: File): Promise<boolean> {
  if (isAssetFile(file.name)) {
    session.onImportAsset(file);
    return false;
  }
  return session.openFileBytes(new Uint8Array(await file.arrayBuffer()), file.name);
}

/**
 * Lets files be dropped anywhere on `target` (the first file is taken). Graph editors'
 * own drags (palette items) carry no files and pass through. Returns the unsubscribe.
 */
export function acceptFileDrops(target: HTMLElement | Window, session: EditorSession, onDragging: (on: boolean) => void): () => void {
  const hasFiles = (e: DragEvent): boolean => e.dataTransfer !== null && [...e.dataTransfer.types].includes('Files');
  const over = (e: Event): void => {
    if (!hasFiles(e as DragEvent)) return;
    e.preventDefault();
    onDragging(true);
  };
  const leave = (e: Event): void => {
    if ((e as DragEvent).relatedTarget === null) onDragging(false);
  };
  const drop = (e: Event): void => {
    const d = e as DragEvent;
    if (!hasFiles(d)) return;
    d.preventDefault();
    onDragging(false);
    const file = d.dataTransfer?.files[0];
    if (file !== undefined) void takeFile(session, file);
  };
  target.addEventListener('dragover', over);
  target.addEventListener('dragleave', leave);
  target.addEventListener('drop', drop);
  return () => {
    target.removeEventListener('dragover', over);
    target.removeEventListener('dragleave', leave);
    target.removeEventListener('drop', drop);
  };
}
