/**
 * `<NodeInspector>`: the selected tree node's id and arguments as fields: a choice for enum
 * and boolean ports, a text field for the others (read by the port's type; `$name` offers
 * the tree parameters that fit), each argument's diagnostics under it. Every commit is an
 * edit result handed to `onEdit`.
 */
import type { ReactElement } from 'react';
import type { NodeTypeRegistry } from '../../behavior/tree/index.ts';
import { CommitField } from './behavior-field.tsx';
import { portFields, type PortField } from './inspector-model.ts';
import type { NodeDiagnostic } from './node-diagnostics.ts';
import { parsePortInput } from './port-input.ts';
import type { TreeDocument } from './tree-document.ts';
import { setArg, setNodeId, type EditResult } from './tree-edits.ts';
import { nodeAt, nodeKey, type NodePath } from './tree-paths.ts';

export interface NodeInspectorProps {
  readonly tree: TreeDocument;
  readonly registry: NodeTypeRegistry;
  readonly path: NodePath;
  readonly diagnostics: readonly NodeDiagnostic[];
  readonly readOnly: boolean;
  /** Returns why the edit was refused, or null. */
  readonly onEdit: (result: EditResult) => string | null;
}

function ChoiceField({ f, testId, readOnly, onValue }: { f: PortField; testId: string; readOnly: boolean; onValue: (v: unknown) => void }): ReactElement {
  const options = f.type === 'boolean' ? ['true', 'false'] : [...(f.values ?? [])];
  const current = f.value === undefined ? '' : String(f.value);
  return (
    <select data-testid={testId} value={current} disabled={readOnly} onChange={(e) => {
      const v = e.target.value;
      onValue(v === '' ? undefined : f.type === 'boolean' && (v === 'true' || v === 'false') ? v === 'true' : v);
    }}>
      <option value="">{f.required ? '(choose)' : '(default)'}</option>
      {[...options, ...f.params].map((o) => <option key={o} value={o}>{o}</option>)}
      {current !== '' && !options.includes(current) && !f.params.includes(current) && <option value={current}>{current}</option>}
    </select>
  );
}

/** The inspector of one tree node. */
export function NodeInspector({ tree, registry, path, diagnostics, readOnly, onEdit }: NodeInspectorProps): ReactElement | null {
  const node = nodeAt(tree, path);
  if (node === undefined) return null;
  const key = nodeKey(path);
  const spec = registry[node.type];
  const fields = portFields(tree, registry, path, diagnostics);
  const general = diagnostics.filter((d) => d.port === undefined);
  return (
    <div className="bt-inspector" data-testid="bt-node-inspector" data-node={key}>
      <h4>{node.type}<span className="bt-inspector-category">{spec?.category ?? 'unknown type'}</span></h4>
      {spec !== undefined && <p className="bt-inspector-description">{spec.description}</p>}
      <label className="bt-inspector-row">
        <span>id</span>
        <CommitField testId="bt-node-id" label="node id" value={node.id ?? ''} placeholder="(none)" disabled={readOnly}
          onCommit={(text) => onEdit(setNodeId(tree, path, text.trim()))} />
      </label>
      {fields.map((f) => {
        const testId = `bt-arg-${f.port}`;
        const listId = `bt-params-${key}-${f.port}`;
        return (
          <div key={f.port} className={`bt-inspector-row${f.diagnostics.length > 0 ? ' bt-row-bad' : ''}`} title={f.description}>
            <span>{f.port}{f.required ? ' *' : ''}<small>{f.typeText}</small></span>
            {f.type === 'enum' || f.type === 'boolean'
              ? <ChoiceField f={f} testId={testId} readOnly={readOnly} onValue={(v) => { onEdit(setArg(tree, path, f.port, v)); }} />
              : (
                <>
                  <CommitField testId={testId} label={f.port} value={f.text} placeholder={f.typeText} list={listId} disabled={readOnly}
                    onCommit={(text) => {
                      const read = parsePortInput(text, f.type);
                      if (!read.ok) return read.reason;
                      return onEdit(setArg(tree, path, f.port, read.value));
                    }} />
                  <datalist id={listId}>{f.params.map((p) => <option key={p} value={p} />)}</datalist>
                </>
              )}
            {f.diagnostics.map((d, i) => <div key={i} className={`bt-diag-text-${d.severity}`} data-testid={`${testId}-diag`}>{d.message}</div>)}
          </div>
        );
      })}
      {general.map((d, i) => <div key={i} className={`bt-diag-text-${d.severity}`} data-testid="bt-node-inspector-diag">{d.message}</div>)}
    </div>
  );
}
