/**
 * The palette of nodes the pose graph editor can add, read from the registry: every
 * choreographer type (generators, then transformers), a blend, every filter and probe type,
 * and the output. Each item says what node it makes and gives a stable test id.
 */
import type { PoseNodeRegistry } from '../../core/coordinator/index.ts';

/** What a palette item adds. */
export type PaletteNodeSpec =
  | { readonly type: 'choreographer'; readonly choreographer: string }
  | { readonly type: 'blend' }
  | { readonly type: 'filter'; readonly filter: string }
  | { readonly type: 'probe'; readonly probe: string }
  | { readonly type: 'output' };

/** One palette entry. */
export interface PaletteItem {
  readonly spec: PaletteNodeSpec;
  /** The group it is listed under. */
  readonly group: 'generators' | 'transformers' | 'blend' | 'filters' | 'probes' | 'output';
  readonly label: string;
  readonly description: string;
  /** `pg-palette-<group>-<name>`. */
  readonly testId: string;
}

/** The palette for `registry`: groups in a fixed order, names sorted within each. */
export function paletteItems(registry: PoseNodeRegistry): PaletteItem[] {
  const generators: PaletteItem[] = [];
  const transformers: PaletteItem[] = [];
  for (const name of [...registry.choreographers.types()].sort()) {
    const type = registry.choreographers.get(name);
    if (type === undefined) continue;
    const group = type.kind === 'generator' ? 'generators' : 'transformers';
    const item: PaletteItem = {
      spec: { type: 'choreographer', choreographer: name }, group, label: name,
      description: type.description ?? `${type.kind} choreographer`, testId: `pg-palette-${group}-${name}`,
    };
    (type.kind === 'generator' ? generators : transformers).push(item);
  }
  const filters = [...registry.filters.keys()].sort().map((name): PaletteItem => ({
    spec: { type: 'filter', filter: name }, group: 'filters', label: name,
    description: registry.filters.get(name)?.description ?? 'filter', testId: `pg-palette-filters-${name}`,
  }));
  const probes = [...registry.probes.keys()].sort().map((name): PaletteItem => ({
    spec: { type: 'probe', probe: name }, group: 'probes', label: name,
    description: registry.probes.get(name)?.description ?? 'probe', testId: `pg-palette-probes-${name}`,
  }));
  return [
    ...generators,
    ...transformers,
    { spec: { type: 'blend' }, group: 'blend', label: 'blend', description: 'Blends n weighted inputs joint by joint.', testId: 'pg-palette-blend' },
    ...filters,
    ...probes,
    { spec: { type: 'output' }, group: 'output', label: 'output', description: 'The final pose, shown on the display model.', testId: 'pg-palette-output' },
  ];
}

/** The drag-and-drop data type of a palette item dragged onto the canvas. */
export const PALETTE_MIME = 'application/x-adapt-posegraph-node';

/** The palette spec dropped as `text` (JSON of a spec), if it is one of `items`; else null. */
export function paletteSpecFromText(text: string, items: readonly PaletteItem[]): PaletteNodeSpec | null {
  let doc: unknown;
  try {
    doc = JSON.parse(text);
  } catch {
    return null;
  }
  const wanted = JSON.stringify(doc);
  return items.find((item) => JSON.stringify(item.spec) === wanted)?.spec ?? null;
}
