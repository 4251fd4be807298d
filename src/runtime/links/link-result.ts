/** The result of reading a scene from a link or a URL, and the shared bytes-to-JSON step. */
import { diagnostic, type Diagnostic, type DiagnosticCode } from '../../core/diagnostics/index.ts';

/** A scene read from a link or URL: its text and the parsed JSON, or why it was refused. */
export type LinkResult =
  | { ok: true; text: string; value: unknown }
  | { ok: false; diagnostics: Diagnostic[] };

/** A refused result with one diagnostic at path `['link']`. */
export function linkFailure(code: DiagnosticCode, message: string): LinkResult {
  return { ok: false, diagnostics: [diagnostic(code, ['link'], message)] };
}

/**
 * Decodes UTF-8 (strictly: invalid sequences are refused) and parses JSON. The value is
 * data only; nothing in it is evaluated. Failures are `link/json`.
 */
export function parseSceneBytes(bytes: Uint8Array): LinkResult {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true, ignoreBOM: false }).decode(bytes);
  } catch {
    return linkFailure('link/json', 'The scene text is not valid UTF-8.');
  }
  try {
    return { ok: true, text, value: JSON.parse(text) as unknown };
  } catch (e) {
    return linkFailure('link/json', `The scene text is not valid JSON: ${e instanceof Error ? e.message : String(e)}`);
  }
}
