/**
 * `<BehaviorPalette registry onPick>`: the registry's node types in groups (composites,
 * decorators, actions by capability, other leaves), each with its ports and their types, a
 * search field, click to pick (the editor adds it under the selected node) or drag onto a
 * node of the canvas (the drag carries the type as `PALETTE_DRAG_TYPE`).
 */
import { useMemo, useState, type ReactElement } from 'react';
import type { NodeTypeRegistry } from '../../behavior/tree/index.ts';
import { filterPalette, paletteGroups, PALETTE_DRAG_TYPE } from './palette.ts';
import './behavior-editor.css';

export interface BehaviorPaletteProps {
  readonly registry: NodeTypeRegistry;
  readonly onPick?: (type: string) => void;
  readonly disabled?: boolean;
}

/** The node palette. */
export function BehaviorPalette({ registry, onPick, disabled = false }: BehaviorPaletteProps): ReactElement {
  const groups = useMemo(() => paletteGroups(registry), [registry]);
  const [query, setQuery] = useState('');
  const shown = useMemo(() => filterPalette(groups, query), [groups, query]);
  return (
    <div className="bt-palette" data-testid="bt-palette">
      <input
        className="bt-palette-search" data-testid="bt-palette-search" placeholder="Search node types"
        value={query} onChange={(e) => setQuery(e.target.value)}
      />
      {shown.map((g) => (
        <section key={g.id} className="bt-palette-group" data-testid={`bt-palette-group-${g.id}`}>
          <h4>{g.label}</h4>
          {g.items.map((it) => (
            <button
              type="button" key={it.type} className={`bt-palette-item bt-cat-${g.id}`} data-testid={`bt-palette-${it.type}`}
              disabled={disabled} draggable={!disabled} title={it.description}
              onClick={() => onPick?.(it.type)}
              onDragStart={(e) => { e.dataTransfer.setData(PALETTE_DRAG_TYPE, it.type); e.dataTransfer.effectAllowed = 'copy'; }}
            >
              <span className="bt-palette-type">{it.type}</span>
              {it.capability !== undefined && <span className="bt-palette-capability">{it.capability}</span>}
              {it.ports.length > 0 && (
                <span className="bt-palette-ports">
                  {it.ports.map((p) => <span key={p.name} className={p.required ? 'bt-port-required' : ''}>{p.name}: {p.typeText}</span>)}
                </span>
              )}
            </button>
          ))}
        </section>
      ))}
    </div>
  );
}
