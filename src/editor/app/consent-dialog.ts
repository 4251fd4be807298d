/**
 * The question before a scene's remote assets are fetched (src/runtime/links
 * confirmRemoteAssets): the page's own `<dialog>` in index.html (the editor page), so it can be asked before
 * the React app is up and a test can click it.
 */

function part<T extends HTMLElement>(id: string): T {
  const e = document.getElementById(id);
  if (e === null) throw new Error(`[editor] index.html lacks #${id}`);
  return e as T;
}

/** Asks whether assets from `origins` may be fetched; resolves to the answer. */
export function askRemoteAssets(origins: string[]): Promise<boolean> {
  const dialog = part<HTMLDialogElement>('consent');
  part('consent-origins').textContent = origins.join(', ');
  dialog.showModal();
  return new Promise((resolve) => {
    const answer = (yes: boolean) => (): void => {
      dialog.close();
      resolve(yes);
    };
    part('consent-yes').onclick = answer(true);
    part('consent-no').onclick = answer(false);
  });
}
