/**
 * A scene that exercises every overlay, for the viewer's demo page and its tests: the
 * conversation example (public/assets/scenes/conversation.json) with its event's tree
 * swapped for one in which the two actors walk to their spots, face each other and talk
 * (`say` lines while they gesture), a phone that bob holds (a smart object with a holder), a
 * cup attached to ann's left hand (a prop), and a region trigger beside them (tagged so that
 * nobody sets it off). Plain JSON in, plain JSON out: validate it before running it.
 */

/** The lines of the demo's chat, in order: who says what (the other one gestures meanwhile). */
export const DEMO_LINES: readonly { readonly actor: 'a' | 'b'; readonly text: string; readonly gesture: string }[] = [
  { actor: 'a', text: 'Bob! Long time no see.', gesture: 'beat-open-palms' },
  { actor: 'b', text: 'Ann! How have you been?', gesture: 'nod' },
  { actor: 'a', text: 'Busy. The new job keeps me running.', gesture: 'shrug' },
  { actor: 'b', text: 'Tell me everything.', gesture: 'beat-sweep' },
];

/** Seconds each demo line lasts. */
export const DEMO_LINE_SECONDS = 2;

function chatTree(): Record<string, unknown> {
  const both = (type: string, a: Record<string, unknown>, b: Record<string, unknown>) => ({
    type: 'parallel', args: { policy: 'all' }, children: [{ type, args: a }, { type, args: b }],
  });
  return {
    kind: 'behavior-tree', schemaVersion: 1, id: 'chat',
    description: 'Two actors meet, face each other and talk: each line is said while its speaker gestures.',
    params: { a: { type: 'actor' }, b: { type: 'actor' }, meetA: { type: 'point', default: [0, 0, 0] }, meetB: { type: 'point', default: [1.2, 0, 0] } },
    root: {
      type: 'sequence',
      children: [
        both('goTo', { target: '$meetA', actor: '$a' }, { target: '$meetB', actor: '$b' }),
        both('face', { target: '$b', actor: '$a' }, { target: '$a', actor: '$b' }),
        ...DEMO_LINES.map((l) => ({
          type: 'parallel', args: { policy: 'all' }, children: [
            { type: 'say', args: { text: l.text, duration: DEMO_LINE_SECONDS, actor: `$${l.actor}` } },
            { type: 'gesture', args: { name: l.gesture, actor: `$${l.actor}` } },
          ],
        })),
      ],
    },
  };
}

/** The demo scene made from the conversation example's JSON (not modified). */
export function viewerDemoScene(conversation: Readonly<Record<string, unknown>>): Record<string, unknown> {
  const doc = structuredClone(conversation) as Record<string, unknown> & { trees: unknown[]; triggers: { event?: { tree?: string; args?: Record<string, unknown> } }[] };
  doc.title = 'Viewer demo: a chat';
  doc.trees = [...doc.trees, chatTree()];
  doc.triggers = doc.triggers.map((t) => {
    if (t.event === undefined) return t;
    const { turns: _turns, ...args } = t.event.args ?? {};
    return { ...t, event: { ...t.event, tree: 'chat', args } };
  });
  doc.triggers.push({
    id: 'corner', kind: 'region', min: [2, -3], max: [4, -1.5], tag: 'nobody',
    event: { id: 'corner-visit', tree: 'idle', priority: 1 },
  } as never);
  doc.smartObjects = [{ id: 'phone', kind: 'phone', position: [1.5, 0, 2], holder: 'bob' }];
  doc.props = [{ id: 'cup', kind: 'cup', attachedTo: { actor: 'ann', joint: 'leftHand', offset: [0, -0.05, 0.04] } }];
  return doc;
}
