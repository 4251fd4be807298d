/**
 * The inspector on the right: what the selection is and its fields. A character, a pose
 * graph node and an event have their own editors (character-inspector.tsx,
 * node-inspector.tsx, event-inspector.tsx); the other kinds show what they are and where to
 * edit them.
 */
import { jsonPath } from '../../core/diagnostics/index.ts';
import { CharacterInspector } from './character-inspector.tsx';
import { EventInspector } from './event-inspector.tsx';
import { NodeInspector } from './node-inspector.tsx';
import { useApp, useDoc } from './session-context.ts';

/** A list entry's fields as short text, for the kinds without an editor of their own. */
function Summary({ value, testId }: { readonly value: unknown; readonly testId: string }) {
  const entries = typeof value === 'object' && value !== null ? Object.entries(value) : [];
  return (
    <dl className="ed-summary" data-testid={testId}>
      {entries.filter(([k]) => k !== 'id').map(([k, v]) => (
        <div key={k} className="ed-summary-row"><dt>{k}</dt><dd>{typeof v === 'object' ? JSON.stringify(v).slice(0, 120) : String(v)}</dd></div>
      ))}
    </dl>
  );
}

/** The diagnostics of the document under the selection's path. */
function SelectionProblems({ prefix }: { readonly prefix: readonly (string | number)[] }) {
  const diagnostics = useDoc((s) => s.diagnostics);
  const mine = diagnostics.filter((d) => prefix.every((p, i) => d.path[i] === p));
  if (mine.length === 0) return null;
  return (
    <ul className="ed-problems" data-testid="insp-problems">
      {mine.map((d, i) => <li key={i} className={`ed-tone-${d.severity}`}>{jsonPath(d.path)}: {d.message}</li>)}
    </ul>
  );
}

/** The inspector panel. */
export function Inspector() {
  const { ui } = useApp();
  const doc = useDoc((s) => s.doc);
  const selection = useDoc((s) => s.selection);
  let body = <p className="ed-note" data-testid="insp-empty">Select something in the outliner, the viewer or a graph.</p>;
  let prefix: (string | number)[] | null = null;
  if (selection !== null) {
    switch (selection.kind) {
      case 'character':
        body = <CharacterInspector id={selection.id} />;
        prefix = ['characters', doc.characters.findIndex((c) => c.id === selection.id)];
        break;
      case 'event':
        body = <EventInspector id={selection.id} />;
        prefix = ['events', doc.events.findIndex((e) => e.id === selection.id)];
        break;
      case 'posegraphNode':
        body = <NodeInspector characterType={selection.characterType} id={selection.id} />;
        break;
      case 'posegraphEdge':
        body = <p className="ed-note" data-testid="insp-edge">Edge {selection.id} of {selection.characterType}: edit its weight on the edge in the graph.</p>;
        break;
      case 'characterType': {
        const t = doc.characterTypes.find((x) => x.id === selection.id);
        prefix = ['characterTypes', doc.characterTypes.findIndex((x) => x.id === selection.id)];
        body = (
          <div className="ed-inspector-body" data-testid="insp-character-type">
            <h3>{selection.id}<small>character type</small></h3>
            <p className="ed-note">{t?.posegraph?.nodes.length ?? 0} pose graph nodes, {Object.keys(t?.capabilities ?? {}).length} capabilities.</p>
            <button type="button" data-testid="insp-open-posegraph" onClick={() => ui.getState().showCharacterType(selection.id)}>Edit the pose graph</button>
          </div>
        );
        break;
      }
      case 'tree':
        prefix = ['trees', doc.trees.findIndex((x) => x.id === selection.id)];
        body = (
          <div className="ed-inspector-body" data-testid="insp-tree">
            <h3>{selection.id}<small>behavior tree</small></h3>
            <button type="button" data-testid="insp-open-tree" onClick={() => ui.getState().showBehavior({ kind: 'tree', id: selection.id })}>Edit the tree</button>
            <Summary value={{ description: doc.trees.find((x) => x.id === selection.id)?.description ?? '' }} testId="insp-summary" />
          </div>
        );
        break;
      default: {
        const list = selection.kind === 'trigger' ? doc.triggers : selection.kind === 'smartObject' ? doc.smartObjects : doc.props;
        const key = selection.kind === 'trigger' ? 'triggers' : selection.kind === 'smartObject' ? 'smartObjects' : 'props';
        prefix = [key, list.findIndex((x) => x.id === selection.id)];
        body = (
          <div className="ed-inspector-body" data-testid={`insp-${selection.kind}`}>
            <h3>{selection.id}<small>{selection.kind}</small></h3>
            <Summary value={list.find((x) => x.id === selection.id)} testId="insp-summary" />
          </div>
        );
      }
    }
  }
  return (
    <aside className="ed-inspector" data-testid="inspector">
      <h2 className="ed-panel-title">Inspector</h2>
      {body}
      {prefix !== null && <SelectionProblems prefix={prefix} />}
    </aside>
  );
}
