/**
 * The pose graph palette: the registry's node types in groups. Click an item to add it
 * below the graph, or drag it onto the canvas to add it where it is dropped.
 */
import type { DragEvent } from 'react';
import { PALETTE_MIME, type PaletteItem, type PaletteNodeSpec } from './palette.ts';

const GROUP_TITLES: Record<PaletteItem['group'], string> = {
  generators: 'Generators',
  transformers: 'Transformers',
  blend: 'Blend',
  filters: 'Filters',
  probes: 'Probes',
  output: 'Output',
};

/** Props of {@link PosePalette}. */
export interface PosePaletteProps {
  readonly items: readonly PaletteItem[];
  /** Adds the node an item makes (clicked: no drop point). */
  readonly onAdd: (spec: PaletteNodeSpec) => void;
}

/** The palette panel. */
export function PosePalette({ items, onAdd }: PosePaletteProps) {
  const groups = [...new Set(items.map((i) => i.group))];
  const onDragStart = (event: DragEvent, item: PaletteItem): void => {
    event.dataTransfer.setData(PALETTE_MIME, JSON.stringify(item.spec));
    event.dataTransfer.effectAllowed = 'copy';
  };
  return (
    <nav className="pg-palette" data-testid="pg-palette" aria-label="Pose graph nodes">
      {groups.map((group) => (
        <section key={group} className="pg-palette-group">
          <h4 className="pg-palette-title">{GROUP_TITLES[group]}</h4>
          {items.filter((i) => i.group === group).map((item) => (
            <button
              key={item.testId}
              type="button"
              draggable
              className={`pg-palette-item pg-palette-item--${item.group}`}
              data-testid={item.testId}
              title={item.description}
              onClick={() => onAdd(item.spec)}
              onDragStart={(e) => onDragStart(e, item)}
            >
              {item.label}
            </button>
          ))}
        </section>
      ))}
    </nav>
  );
}
