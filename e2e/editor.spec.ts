import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import type { EditorTestHook } from '../src/editor/app/test-hook.ts';
import { encodeSceneLink } from '../src/runtime/links/index.ts';

/**
 * The editor (index.html, the app's main page) in headless Chromium, used as a new user would:
 * - it opens with the plaza playing;
 * - a pose graph edge drawn by dragging between two handles changes the pose at the same
 *   simulated time, and undo brings the old poses back;
 * - a connection that would make a cycle is refused;
 * - a node's params are edited against its schema, and a slider goes straight to the
 *   running coordinators;
 * - an event authored in the behavior tab starts, and its statuses show in the monitor;
 * - a share link opened in a fresh browser context (no storage) runs the same scene to the
 *   same pose hash;
 * - an edit survives a reload through autosave's recovery;
 * - a broken link, an invalid scene and a file that is not a scene open nothing and show
 *   their diagnostics;
 * - dropped files and the gallery open scenes.
 *
 * The scenes are small, and the simulation is stepped by the transport or the `?test` hook,
 * never waited for in real time.
 */
const SCENE = 'scene=assets/scenes/conversation.json';
const conversation = (): Record<string, unknown> => JSON.parse(readFileSync('public/assets/scenes/conversation.json', 'utf8')) as Record<string, unknown>;

test.use({ viewport: { width: 1280, height: 800 } });

/** Opens the editor with `?test` and more; resolves once it runs, with the errors the page logs. */
async function openEditor(page: Page, query = SCENE, hash = ''): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`/?test&${query}${hash}`);
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt!.ready);
  return errors;
}

/** Pauses, goes back to frame 0 and steps `frames` frames. */
async function runTo(page: Page, frames: number): Promise<void> {
  const pause = page.getByTestId('transport-pause');
  if (await pause.isEnabled()) await pause.click();
  await page.getByTestId('transport-reset').click();
  await page.evaluate((n) => window.__adapt!.step(n), frames);
  await expect(page.getByTestId('transport-time')).toHaveAttribute('data-frame', String(frames));
}

const hash = (page: Page): Promise<number> => page.evaluate(async () => window.__adapt!.hash());
const frame = (page: Page): Promise<number> => page.evaluate(() => window.__adapt!.frame());
interface Doc {
  title?: string;
  characters: { id: string; position: number[] }[];
  characterTypes: {
    posegraph: { edges: { from: string; to: string }[]; nodes: { id: string; params?: Record<string, unknown> }[]; params: Record<string, { default: number }> };
  }[];
  events: Record<string, unknown>[];
  camera?: { position: number[]; target: number[]; fov: number };
}
/** The editor's document, read from the page. */
const docOf = (page: Page): Promise<Doc> =>
  page.evaluate(() => (window.__adapt as EditorTestHook).editor().session.store.getState().doc as unknown as Doc);
const edgesOf = async (page: Page) => (await docOf(page)).characterTypes[0].posegraph.edges;

/** Drags from one handle to another with the mouse, as a user draws a connection. */
async function dragHandle(page: Page, from: string, to: string): Promise<void> {
  const a = await page.getByTestId(from).boundingBox();
  const b = await page.getByTestId(to).boundingBox();
  if (a === null || b === null) throw new Error(`no box for ${from} or ${to}`);
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2 + 20, { steps: 5 });
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 8 });
  await page.mouse.up();
}

/** Commits a text into an inspector field (Enter). */
async function commit(page: Page, testId: string, text: string): Promise<void> {
  const field = page.getByTestId(testId);
  await field.fill(text);
  await field.press('Enter');
}

test('opens with the plaza playing, with no errors', async ({ page }) => {
  const errors = await openEditor(page, 'x');
  await expect(page.getByTestId('tb-doc-name')).toContainText('Plaza');
  await expect(page.getByTestId('outline-characters').locator('li')).toHaveCount(12);
  const start = await frame(page);
  await expect.poll(() => frame(page), { timeout: 30_000 }).toBeGreaterThan(start + 10);
  await expect(page.getByTestId('transport-pause')).toBeEnabled();
  // the inspector's per-bone view: a walking character's legs are locomotion's
  await page.getByTestId('outline-character-ann').click();
  await page.getByTestId('insp-contributions').locator('summary').click();
  const leg = page.getByTestId('insp-contrib-leftUpperLeg').locator('[data-choreographer="locomotion"]');
  await expect(leg).toHaveCount(1);
  expect(Number(await leg.getAttribute('data-share'))).toBeGreaterThan(0.9);
  // orbit the camera by dragging on empty ground, save the view into the scene, undo it
  const before = (await docOf(page)).camera;
  const box = (await page.getByTestId('viewport-canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.85, box.y + box.height * 0.9);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.8, { steps: 8 });
  await page.mouse.up();
  await page.getByTestId('viewport-save-view').click();
  const saved = (await docOf(page)).camera;
  expect(saved).toBeDefined();
  expect(saved).not.toEqual(before);
  await page.getByTestId('tb-undo').click();
  expect((await docOf(page)).camera).toEqual(before);
  expect(errors).toEqual([]);
});

test('a pose graph edge drawn by dragging changes the pose (undoably); a cycle is refused; params edit live', async ({ page }) => {
  const errors = await openEditor(page);
  await runTo(page, 60);
  const before = await hash(page);
  const edges = (await edgesOf(page)).length;
  await dragHandle(page, 'pg-handle-gesture-out', 'pg-handle-blend4-in2');
  await expect.poll(async () => (await edgesOf(page)).length).toBe(edges + 1);
  expect((await edgesOf(page)).at(-1)).toEqual({ from: 'gesture', to: 'blend4' });
  // the scene was re-simulated to the same frame with the new graph
  await expect.poll(() => frame(page)).toBe(60);
  const after = await hash(page);
  expect(after).not.toBe(before);
  // undo and redo re-simulate too: back to the very poses before the edge, and forward again
  await page.getByTestId('tb-undo').click();
  await expect.poll(async () => (await edgesOf(page)).length).toBe(edges);
  await expect.poll(() => frame(page)).toBe(60);
  expect(await hash(page)).toBe(before);
  await page.getByTestId('tb-redo').click();
  await expect.poll(async () => (await edgesOf(page)).length).toBe(edges + 1);
  await expect.poll(() => frame(page)).toBe(60);
  expect(await hash(page)).toBe(after);

  await dragHandle(page, 'pg-handle-blend4-out', 'pg-handle-blend0-in2');
  await expect(page.getByTestId('pg-toast')).toHaveAttribute('data-code', 'editor/connection-refused');
  expect((await edgesOf(page)).length).toBe(edges + 1);

  // a choreographer's params, edited in the inspector against its schema
  await page.getByTestId('pg-node-title-gesture').click();
  await expect(page.getByTestId('insp-node')).toContainText('gesture');
  await commit(page, 'insp-node-param-fadeIn', '9');
  await expect(page.getByTestId('insp-node-param-fadeIn-error')).toHaveText('at most 5');
  await commit(page, 'insp-node-param-fadeIn', '0.5');
  await expect.poll(async () => (await docOf(page)).characterTypes[0].posegraph.nodes.find((n) => n.id === 'gesture')?.params).toEqual({ fadeIn: 0.5 });

  // a slider goes straight to the running coordinators (no rebuild) and into the document
  const runState = () => page.evaluate(() => {
    const s = (window.__adapt as EditorTestHook).editor().session.runner.state.getState();
    return { builds: s.builds, target: s.sim?.world.character('ann')?.coordinator.getParamTarget('wg') };
  });
  const { builds } = await runState();
  await page.getByTestId('pg-param-wg').fill('0.5');
  await expect.poll(async () => (await docOf(page)).characterTypes[0].posegraph.params.wg.default).toBe(0.5);
  expect(await runState()).toEqual({ builds, target: 0.5 });
  expect(errors).toEqual([]);
});

test('an event authored in the behavior tab starts, and the monitor shows its statuses', async ({ page }) => {
  const doc = { ...conversation(), triggers: [] };
  const errors = await openEditor(page, 'q', `#${encodeSceneLink(JSON.stringify(doc))}`);
  await runTo(page, 30);
  await page.getByTestId('tab-behavior').click();
  await page.getByTestId('bt-new-event-tree').selectOption('conversation');
  await page.getByTestId('bt-new-event').click();
  await expect(page.getByTestId('insp-event')).toContainText('conversation2');
  await commit(page, 'insp-event-role-a', 'ann');
  await commit(page, 'insp-event-role-b', 'bob');
  await commit(page, 'insp-event-priority', '20');
  expect((await docOf(page)).events.at(-1)).toMatchObject({ id: 'conversation2', tree: 'conversation', priority: 20, bindings: [{ param: 'a', actor: 'ann' }, { param: 'b', actor: 'bob' }] });
  await page.getByTestId('bt-start-event').click();
  await page.getByTestId('transport-step-count').fill('30');
  await page.getByTestId('transport-step').click();
  await expect(page.getByTestId('transport-time')).toHaveAttribute('data-frame', '60');
  await expect(page.getByTestId('monitor-event-conversation2#1')).toHaveAttribute('data-status', 'running');
  await expect(page.getByTestId('monitor-instance')).toHaveText('conversation2#1');
  await expect(page.getByTestId('bt-actor-ann')).toHaveAttribute('data-state', 'inEvent');
  await expect(page.getByTestId('bt-node-root')).toHaveAttribute('data-status', 'running');
  await expect(page.getByTestId('bt-node-root/0')).toHaveAttribute('data-status', 'running');
  expect(errors).toEqual([]);
});

test('a shared link opens the same scene in a fresh browser context, to the same pose hash', async ({ page, browser }) => {
  const errors = await openEditor(page);
  await page.getByTestId('transport-pause').click();
  await page.getByTestId('outline-character-ann').click();
  await commit(page, 'insp-char-x', '-2');
  await expect.poll(async () => (await docOf(page)).characters[0].position).toEqual([-2, 0, -1]);
  await page.getByTestId('tb-share').click();
  const link = await page.getByTestId('share-link').inputValue();
  expect(link).toMatch(/:\d+\/#scene=1\./);
  await runTo(page, 90);
  const here = await hash(page);

  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const other = await context.newPage();
  const otherErrors: string[] = [];
  other.on('pageerror', (e) => otherErrors.push(e.message));
  await other.goto(link.replace('#', '?test#'));
  await other.waitForFunction(() => window.__adapt !== undefined);
  await other.evaluate(() => window.__adapt!.ready);
  await expect(other.getByTestId('recovery')).toHaveCount(0);
  expect((await docOf(other)).characters[0].position).toEqual([-2, 0, -1]);
  await runTo(other, 90);
  expect(await hash(other)).toBe(here);
  await context.close();
  expect([...errors, ...otherErrors]).toEqual([]);
});

test('an edit survives a reload: the editor offers to recover it', async ({ page }) => {
  const errors = await openEditor(page);
  await page.getByTestId('transport-pause').click();
  await page.getByTestId('outline-character-ann').click();
  await commit(page, 'insp-char-x', '1.5');
  await expect(page.getByTestId('tb-doc-name')).toHaveAttribute('data-dirty', 'true');
  await page.evaluate(() => (window.__adapt as EditorTestHook).flushAutosave());
  await page.reload();
  await page.waitForFunction(() => window.__adapt !== undefined);
  await page.evaluate(() => window.__adapt!.ready);
  expect((await docOf(page)).characters[0].position).toEqual([-3, 0, -1]);
  await expect(page.getByTestId('recovery-text')).toContainText('Set the position of ann');
  await page.getByTestId('recovery-recover').click();
  await expect(page.getByTestId('recovery')).toHaveCount(0);
  expect((await docOf(page)).characters[0].position).toEqual([1.5, 0, -1]);
  await expect(page.getByTestId('tb-doc-name')).toHaveAttribute('data-dirty', 'true');
  expect(errors).toEqual([]);
});

test('a broken link, an invalid scene and a file that is not a scene open nothing and say why', async ({ page }) => {
  await openEditor(page, 'b', '#scene=1.@@@');
  await expect(page.getByTestId('notice-title')).toHaveText('The link opened nothing; a new scene is open instead');
  await expect(page.getByTestId('notice-diagnostic')).toContainText(['(link/encoding)']);
  expect((await docOf(page)).characters.map((c) => c.id)).toEqual(['ann']);
  await expect(page.getByTestId('tb-doc-name')).toContainText('Untitled scene');

  // a link pasted into the open editor's address bar: refused, the current document stays
  await page.getByTestId('notice-dismiss').click();
  const bad = conversation() as { characters: Record<string, unknown>[] };
  bad.characters[1].colour = 'red';
  await page.evaluate((h) => { location.hash = h; }, encodeSceneLink(JSON.stringify(bad)));
  await expect(page.getByTestId('notice-title')).toHaveText('The link opened nothing; the current scene is kept');
  await expect(page.getByTestId('notice-diagnostic')).toHaveText(['$.characters[1].colour: unknown field "colour" (scene/unknown-field)']);
  expect((await docOf(page)).title).toBe('Untitled scene');

  await page.getByTestId('notice-dismiss').click();
  await page.getByTestId('tb-open-input').setInputFiles({ name: 'graph.json', mimeType: 'application/json', buffer: Buffer.from('{"kind":"posegraph","nodes":[]}') });
  await expect(page.getByTestId('notice-title')).toHaveText('"graph.json" opened nothing; the current scene is kept');
  await expect(page.getByTestId('notice-diagnostic')).toHaveText(['$.kind: "graph.json" is a "posegraph" document, not a scene (editor/not-a-scene)']);
  expect((await docOf(page)).title).toBe('Untitled scene');
});

test('a scene file dropped on the page opens, a model goes to the import hook, and the gallery opens examples', async ({ page }) => {
  const errors = await openEditor(page);
  const drop = async (name: string, text: string): Promise<void> => {
    const data = await page.evaluateHandle(([n, t]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([t], n));
      return dt;
    }, [name, text] as const);
    await page.dispatchEvent('[data-testid=editor]', 'dragover', { dataTransfer: data });
    await page.dispatchEvent('[data-testid=editor]', 'drop', { dataTransfer: data });
  };
  await drop('theatre.json', readFileSync('public/assets/scenes/theatre.json', 'utf8'));
  await expect(page.getByTestId('tb-doc-name')).toContainText('Theatre');
  await expect(page.getByTestId('outline-characters').locator('li')).toHaveCount(8);
  await drop('robot.glb', 'glTF');
  await expect(page.getByTestId('notice-title')).toContainText('import not built yet');
  await expect(page.getByTestId('tb-doc-name')).toContainText('Theatre');
  await page.getByTestId('tb-gallery').click();
  await page.getByTestId('gallery-conversation').click();
  await expect(page.getByTestId('tb-doc-name')).toContainText('Conversation (Figure 7)');
  expect((await docOf(page)).characters.map((c) => c.id)).toEqual(['ann', 'bob']);
  expect(errors).toEqual([]);
});

test('the main layout at frame 120 of the conversation (screenshot)', async ({ page }) => {
  const errors = await openEditor(page);
  await runTo(page, 120);
  await page.getByTestId('outline-character-ann').click();
  await expect(page.getByTestId('insp-character')).toBeVisible();
  await page.mouse.move(0, 0);
  expect(errors).toEqual([]);
  await expect(page).toHaveScreenshot('editor-conversation-120.png');
});
