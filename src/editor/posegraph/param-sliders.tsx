/**
 * `<ParamSliders>`: one slider per pose graph parameter, for live changes while the scene
 * plays. Every movement calls `onParam(name, value)` (the caller coalesces them); a
 * parameter's range is its min and max, else [0, 1]. With `onDefault`, each row also has a
 * button that makes the current value the parameter's default (an edit of the document).
 */
import { useState } from 'react';
import type { ParamDef } from '../../core/posegraph/index.ts';
import { paramRange } from './param-edits.ts';

/** Props of {@link ParamSliders}. */
export interface ParamSlidersProps {
  readonly params: Readonly<Record<string, ParamDef>>;
  /** Current values by name (the running scene's); a parameter without one shows its default. */
  readonly values?: Readonly<Record<string, number>>;
  /** Called on every slider movement. */
  readonly onParam: (name: string, value: number) => void;
  /** When given, "set default" buttons call it with the slider's value. */
  readonly onDefault?: (name: string, value: number) => void;
}

const STEPS = 1000;

/** The parameter sliders panel. */
export function ParamSliders({ params, values, onParam, onDefault }: ParamSlidersProps) {
  const [moved, setMoved] = useState<Readonly<Record<string, number>>>({});
  const names = Object.keys(params);
  if (names.length === 0) return <div className="pg-params pg-params--empty" data-testid="pg-params">No parameters</div>;
  return (
    <div className="pg-params" data-testid="pg-params">
      {names.map((name) => {
        const def = params[name];
        const { min, max } = paramRange(def);
        const value = values?.[name] ?? moved[name] ?? def.default;
        return (
          <div key={name} className="pg-param">
            <label className="pg-param-name" htmlFor={`pg-param-${name}`}>{name}</label>
            <input
              id={`pg-param-${name}`}
              className="pg-param-slider"
              data-testid={`pg-param-${name}`}
              type="range"
              min={min}
              max={max}
              step={(max - min) / STEPS}
              value={value}
              onChange={(e) => {
                const v = Number(e.target.value);
                setMoved((m) => ({ ...m, [name]: v }));
                onParam(name, v);
              }}
            />
            <output className="pg-param-value" data-testid={`pg-param-value-${name}`}>{value.toFixed(3)}</output>
            {onDefault !== undefined && (
              <button
                type="button"
                className="pg-param-default"
                data-testid={`pg-param-default-${name}`}
                disabled={value === def.default}
                title={`Make ${value.toFixed(3)} the default of ${name} (now ${def.default})`}
                onClick={() => onDefault(name, value)}
              >
                set default
              </button>
            )}
          </div>
        );
      })}
    </div>
  );
}
