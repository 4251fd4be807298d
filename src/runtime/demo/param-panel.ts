/**
 * The demo page's parameter panel: one labelled range slider per pose graph parameter.
 */

/** What the panel reads and writes: a character's coordinator parameters. */
export interface ParamSource {
  paramNames(): readonly string[];
  getParam(name: string): number;
  setParam(name: string, target: number): void;
}

/** Slider range for one parameter. */
export interface ParamRange {
  min: number;
  max: number;
  step: number;
}

/** Options for {@link createParamPanel}. */
export interface ParamPanelOptions {
  /** Range of the slider for `name`. Default: 0 to 1 in steps of 0.01. */
  rangeOf?: (name: string) => ParamRange;
}

/** A parameter panel; created by {@link createParamPanel}. */
export interface ParamPanel {
  /** Refreshes the labels from the source's current values (cheap when nothing changed). */
  refresh(): void;
  /** Moves the slider of `name` to `value` and sets the parameter, as a user would. */
  set(name: string, value: number): void;
  /** Removes the panel's elements and listeners. */
  dispose(): void;
}

const DEFAULT_RANGE: ParamRange = { min: 0, max: 1, step: 0.01 };

/** Parameter bounds as a compiled pose graph lists them (CompiledParams in core/posegraph). */
export interface ParamBounds {
  readonly names: readonly string[];
  readonly lo: ArrayLike<number>;
  readonly hi: ArrayLike<number>;
}

/**
 * Slider ranges from parameter bounds: weights (bounds inside 0..1, which unbounded weight
 * parameters get, open by an epsilon) show as 0..1; other finite bounds as they are; an
 * infinite bound falls back to 0 or 1. A hundred steps across the range.
 */
export function paramRangesFrom(bounds: ParamBounds): (name: string) => ParamRange {
  return (name: string): ParamRange => {
    const i = bounds.names.indexOf(name);
    if (i < 0) return DEFAULT_RANGE;
    const lo = bounds.lo[i], hi = bounds.hi[i];
    if (lo >= 0 && hi <= 1) return DEFAULT_RANGE;
    const min = Number.isFinite(lo) ? lo : Math.min(0, hi - 1);
    const max = Number.isFinite(hi) ? hi : Math.max(1, min + 1);
    return { min, max, step: (max - min) / 100 };
  };
}

interface Row {
  name: string;
  input: HTMLInputElement;
  value: HTMLOutputElement;
  shown: number;
  onInput: () => void;
}

/**
 * Builds one row per parameter of `source` inside `container`: a label with the parameter's
 * name and current value, and a range input (`data-param="<name>"`) that sets the parameter's
 * target on every input event. Shows a note when there are no parameters.
 */
export function createParamPanel(container: HTMLElement, source: ParamSource, options: ParamPanelOptions = {}): ParamPanel {
  const rangeOf = options.rangeOf ?? (() => DEFAULT_RANGE);
  const doc = container.ownerDocument;
  const rows: Row[] = [];
  const list = doc.createElement('div');
  list.className = 'param-list';
  const names = source.paramNames();
  if (names.length === 0) {
    const note = doc.createElement('p');
    note.className = 'param-empty';
    note.textContent = 'No pose graph parameters.';
    list.append(note);
  }
  for (const name of names) {
    const range = rangeOf(name);
    const label = doc.createElement('label');
    label.className = 'param';
    const title = doc.createElement('span');
    title.className = 'param-name';
    title.textContent = name;
    const value = doc.createElement('output');
    value.className = 'param-value';
    const input = doc.createElement('input');
    input.type = 'range';
    input.min = String(range.min);
    input.max = String(range.max);
    input.step = String(range.step);
    input.dataset.param = name;
    input.setAttribute('aria-label', name);
    const current = source.getParam(name);
    input.value = String(current);
    const row: Row = { name, input, value, shown: NaN, onInput: () => source.setParam(name, Number(input.value)) };
    input.addEventListener('input', row.onInput);
    label.append(title, value, input);
    list.append(label);
    rows.push(row);
  }
  container.append(list);

  function refresh(): void {
    for (let i = 0; i < rows.length; i++) {
      const row = rows[i];
      // Compare at display precision so an unchanged label costs no string work.
      const shown = Math.round(source.getParam(row.name) * 100);
      if (shown === row.shown) continue;
      row.shown = shown;
      row.value.textContent = (shown / 100).toFixed(2);
    }
  }

  refresh();
  return {
    refresh,
    set(name: string, value: number): void {
      const row = rows.find((r) => r.name === name);
      if (!row) throw new Error(`[demo] no parameter "${name}" (have: ${names.join(', ')})`);
      row.input.value = String(value);
      row.onInput();
    },
    dispose(): void {
      for (const row of rows) row.input.removeEventListener('input', row.onInput);
      list.remove();
    },
  };
}
