/**
 * Opening a dropped or picked file of either kind: a project zip (it starts with the zip
 * signature `PK\x03\x04`) or scene JSON text. Both answer as a project does, a scene file with
 * no assets.
 */
import { diagnostic } from '../../core/diagnostics/index.ts';
import type { SceneValidationOptions } from '../../runtime/scene/index.ts';
import { openText } from './open-scene.ts';
import { openProject, type ProjectOpenResult } from './project-file.ts';

const ZIP_SIGNATURE = [0x50, 0x4b, 0x03, 0x04];

/** Whether the bytes start like a zip file. */
export function looksLikeZip(bytes: Uint8Array): boolean {
  return bytes.length >= ZIP_SIGNATURE.length && ZIP_SIGNATURE.every((b, i) => bytes[i] === b);
}

/** Opens a file's bytes as a project (zip) or a scene (JSON text). */
export function openFile(bytes: Uint8Array, name: string, validation: SceneValidationOptions): ProjectOpenResult {
  if (looksLikeZip(bytes)) return openProject(bytes, validation, name);
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return { ok: false, diagnostics: [diagnostic('editor/not-json', [], `"${name}" is neither a project file nor UTF-8 text`)] };
  }
  const opened = openText(text, name, validation);
  return opened.ok ? { ...opened, assets: new Map() } : opened;
}
