/**
 * The scene outliner on the left: characters, character types, smart objects, props,
 * trees, events and triggers, each a list of ids; a click selects one (in the document
 * store), and a character type, tree or event also opens in the editor area below the viewer.
 */
import type { SceneSelectionKind } from '../document/index.ts';
import { useApp, useDoc } from './session-context.ts';

interface Section {
  readonly kind: SceneSelectionKind;
  readonly title: string;
  readonly ids: readonly string[];
}

/** The outliner panel. */
export function Outliner() {
  const { session, ui } = useApp();
  const doc = useDoc((s) => s.doc);
  const selection = useDoc((s) => s.selection);
  const ids = (list: readonly { readonly id: string }[]) => list.map((x) => x.id);
  const sections: Section[] = [
    { kind: 'character', title: 'Characters', ids: ids(doc.characters) },
    { kind: 'characterType', title: 'Character types', ids: ids(doc.characterTypes) },
    { kind: 'smartObject', title: 'Smart objects', ids: ids(doc.smartObjects) },
    { kind: 'prop', title: 'Props', ids: ids(doc.props) },
    { kind: 'tree', title: 'Trees', ids: ids(doc.trees) },
    { kind: 'event', title: 'Events', ids: ids(doc.events) },
    { kind: 'trigger', title: 'Triggers', ids: ids(doc.triggers) },
  ];
  const pick = (kind: SceneSelectionKind, id: string): void => {
    session.store.getState().select({ kind, id });
    const u = ui.getState();
    if (kind === 'characterType') u.showCharacterType(id);
    else if (kind === 'tree' || kind === 'event') u.showBehavior({ kind, id });
    else if (kind === 'character') {
      const type = doc.characters.find((c) => c.id === id)?.type;
      if (type !== undefined && u.tab === 'posegraph') u.showCharacterType(type);
    }
  };
  return (
    <nav className="ed-outliner" data-testid="outliner" aria-label="Scene outliner">
      <h2 className="ed-panel-title">Scene</h2>
      {sections.map((s) => (
        <section key={s.kind} className="ed-outline-section" data-testid={`outline-${s.kind}s`}>
          <h3>{s.title} <small>{s.ids.length}</small></h3>
          <ul>
            {s.ids.map((id) => {
              const selected = selection !== null && selection.kind === s.kind && selection.id === id;
              return (
                <li key={id}>
                  <button type="button" className={selected ? 'ed-outline-item ed-selected' : 'ed-outline-item'} aria-pressed={selected}
                    data-testid={`outline-${s.kind}-${id}`} onClick={() => pick(s.kind, id)}>{id}</button>
                </li>
              );
            })}
          </ul>
        </section>
      ))}
    </nav>
  );
}
