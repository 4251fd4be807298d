/**
 * The palette's data: the registry's node types (`paletteEntries`) in groups: composites,
 * decorators, actions (task leaves, ordered by the capability they start) and other leaves
 * (wait, condition, subtree calls), each entry with its ports and their types as text.
 * `filterPalette` narrows it by a search string over type, description, capability and port
 * names.
 */
import { paletteEntries, type NodeTypeRegistry, type PaletteEntry, type PortSpec } from '../../behavior/tree/index.ts';

/** The groups, in the order the palette shows them. */
export type PaletteGroupId = 'composites' | 'decorators' | 'actions' | 'leaves';

/** One port as the palette lists it. */
export interface PalettePort {
  readonly name: string;
  /** 'number 0..1e6', 'enum all|any', 'target', ... */
  readonly typeText: string;
  readonly required: boolean;
  readonly description: string;
}

/** One node type in the palette. */
export interface PaletteItem {
  readonly type: string;
  readonly description: string;
  readonly capability?: string;
  /** 0 for leaves, 1 for decorators, 'n' for composites. */
  readonly children: 0 | 1 | 'n';
  readonly ports: readonly PalettePort[];
}

export interface PaletteGroup {
  readonly id: PaletteGroupId;
  readonly label: string;
  readonly items: readonly PaletteItem[];
}

const LABELS: { readonly [k in PaletteGroupId]: string } = {
  composites: 'Composites', decorators: 'Decorators', actions: 'Actions', leaves: 'Leaves',
};

/** A port's type as short text. */
export function portTypeText(port: PortSpec): string {
  if (port.type === 'enum') return `enum ${(port.values ?? []).join('|')}`;
  if (port.type === 'number') {
    const int = port.integer === true ? 'integer' : 'number';
    if (port.min !== undefined || port.max !== undefined) return `${int} ${port.min ?? ''}..${port.max ?? ''}`;
    return int;
  }
  return port.clip === true ? `${port.type} (clip)` : port.type;
}

function item(e: PaletteEntry): PaletteItem {
  return {
    type: e.type, description: e.description, children: e.children,
    ...(e.capability !== undefined ? { capability: e.capability } : {}),
    ports: Object.entries(e.ports).map(([name, p]) => ({ name, typeText: portTypeText(p), required: p.required === true, description: p.description })),
  };
}

function groupOf(e: PaletteEntry): PaletteGroupId {
  if (e.category === 'composite') return 'composites';
  if (e.category === 'decorator') return 'decorators';
  return e.capability !== undefined ? 'actions' : 'leaves';
}

/** The palette of a registry: every node type once, in its group; empty groups left out. */
export function paletteGroups(registry: NodeTypeRegistry): PaletteGroup[] {
  const by: { [k in PaletteGroupId]: PaletteItem[] } = { composites: [], decorators: [], actions: [], leaves: [] };
  for (const e of paletteEntries(registry)) by[groupOf(e)].push(item(e));
  by.actions.sort((a, b) => ((a.capability ?? '') < (b.capability ?? '') ? -1 : (a.capability ?? '') > (b.capability ?? '') ? 1 : 0));
  return (Object.keys(LABELS) as PaletteGroupId[])
    .filter((id) => by[id].length > 0)
    .map((id) => ({ id, label: LABELS[id], items: by[id] }));
}

/** The palette narrowed to entries whose type, description, capability or port names contain `query` (any case). */
export function filterPalette(groups: readonly PaletteGroup[], query: string): PaletteGroup[] {
  const q = query.trim().toLowerCase();
  if (q === '') return [...groups];
  const hit = (it: PaletteItem): boolean =>
    it.type.toLowerCase().includes(q) || it.description.toLowerCase().includes(q)
    || (it.capability ?? '').toLowerCase().includes(q) || it.ports.some((p) => p.name.toLowerCase().includes(q));
  return groups.map((g) => ({ ...g, items: g.items.filter(hit) })).filter((g) => g.items.length > 0);
}

/** The drag-and-drop data type of a palette entry (the node type as text). */
export const PALETTE_DRAG_TYPE = 'application/x-adapt-behavior-node';
