/**
 * The inspector of a character: its position (metres) and heading (radians about +Y), its
 * character type and its personal tree, each edit one undoable transaction of the document
 * (which re-simulates the running scene to the same frame); and the per-bone table of which
 * choreographers make its final pose (contributions-table.tsx).
 */
import { CommitInput, readNumber } from './commit-input.tsx';
import { ContributionsTable } from './contributions-table.tsx';
import { characterFieldTransaction, type CharacterField } from './doc-edits.ts';
import { useApp, useDoc } from './session-context.ts';

const AXES = ['x', 'y', 'z'] as const;

/** The character inspector. */
export function CharacterInspector({ id }: { readonly id: string }) {
  const { session } = useApp();
  const doc = useDoc((s) => s.doc);
  const c = doc.characters.find((x) => x.id === id);
  if (c === undefined) return null;
  const set = (field: CharacterField, value: unknown): string | null => {
    const tx = characterFieldTransaction(session.store.getState().doc, id, field, value);
    if (tx === null) return 'the character is gone';
    session.apply(tx);
    return null;
  };
  const position = c.position;
  return (
    <div className="ed-inspector-body" data-testid="insp-character">
      <h3>{c.id}<small>character</small></h3>
      {AXES.map((axis, k) => (
        <label key={axis} className="ed-row">
          <span className="ed-row-label">{axis}<small>m</small></span>
          <CommitInput testId={`insp-char-${axis}`} label={`${axis} position`} value={String(position[k])}
            onCommit={(t) => {
              const r = readNumber(t);
              if (!r.ok) return r.reason;
              const next = [...position];
              next[k] = r.value;
              return set('position', next);
            }} />
        </label>
      ))}
      <label className="ed-row">
        <span className="ed-row-label">heading<small>rad</small></span>
        <CommitInput testId="insp-char-heading" label="heading" value={String(c.heading)}
          onCommit={(t) => { const r = readNumber(t); return r.ok ? set('heading', r.value) : r.reason; }} />
      </label>
      <label className="ed-row">
        <span className="ed-row-label">type</span>
        <select data-testid="insp-char-type" value={c.type} onChange={(e) => set('type', e.target.value)}>
          {doc.characterTypes.map((t) => <option key={t.id} value={t.id}>{t.id}</option>)}
        </select>
      </label>
      <label className="ed-row">
        <span className="ed-row-label">tree</span>
        <select data-testid="insp-char-tree" value={c.personal?.tree ?? ''}
          onChange={(e) => set('personal', e.target.value === '' ? undefined : { tree: e.target.value, args: {} })}>
          <option value="">(none)</option>
          {doc.trees.map((t) => <option key={t.id} value={t.id}>{t.id}</option>)}
        </select>
      </label>
      {c.personal !== undefined && Object.keys(c.personal.args).length > 0 && (
        <p className="ed-note" data-testid="insp-char-args">args: {JSON.stringify(c.personal.args)}</p>
      )}
      <ContributionsTable id={c.id} />
    </div>
  );
}
