/**
 * Saving a file from the page: a Blob behind a temporary object URL and a clicked `<a
 * download>`. The session takes this as an injectable function, so tests can catch what
 * would be saved.
 */

/** Saves `data` as a file called `name`. */
export type SaveFile = (data: string | Uint8Array, name: string, mime: string) => void;

/** The page's way of saving a file (a download). */
export const downloadFile: SaveFile = (data, name, mime) => {
  const blob = new Blob([typeof data === 'string' ? data : new Uint8Array(data)], { type: mime });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  // the click has started the download; the URL can go once the event loop turns
  setTimeout(() => URL.revokeObjectURL(url), 0);
};

/** `name` with its extension replaced by `ext` (".json", ".zip"). */
export function withExtension(name: string, ext: string): string {
  const base = name.replace(/\.(json|zip)$/i, '');
  return `${base === '' ? 'untitled' : base}${ext}`;
}
