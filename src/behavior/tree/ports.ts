/**
 * Port declarations: the arguments a node type takes, each with a type, and the checks of a
 * literal argument or a `$name` reference against a port. The same declarations drive
 * validation and the editor's palette.
 */
import type { ArgJson, ParamType } from './schema.ts';

/**
 * The type of a port. The parameter types, plus `boolean`, `target` (a point, an actor id
 * or an object id), `enum` (one of `values`), `numbers` (a list of finite numbers >= 0) and
 * `record` (an object of argument values, each checked by the node type itself).
 */
export type PortType = ParamType | 'boolean' | 'target' | 'enum' | 'numbers' | 'record';

/** One argument of a node type. */
export interface PortSpec {
  readonly type: PortType;
  /** One line for the palette and for messages. */
  readonly description: string;
  /** A missing required argument is `behavior/bad-argument`. Default false. */
  readonly required?: boolean;
  /** Bounds for a number (inclusive). */
  readonly min?: number;
  readonly max?: number;
  /** A number must be an integer. */
  readonly integer?: boolean;
  /** The allowed strings of an `enum` port. */
  readonly values?: readonly string[];
  /** A string port whose value names an animation clip of the acting actor (checked at load). */
  readonly clip?: boolean;
}

/** A `$name` reference: the parameter's name, or null when `value` is not one. */
export function paramRef(value: unknown): string | null {
  return typeof value === 'string' && value.length > 1 && value[0] === '$' ? value.slice(1) : null;
}

/** Whether a parameter of type `param` may feed a port of type `port`. */
export function paramFitsPort(param: ParamType, port: PortType): boolean {
  if (param === port) return true;
  if (port === 'target') return param === 'point' || param === 'actor' || param === 'object';
  if (port === 'enum') return param === 'string';
  return false;
}

function isPoint(v: unknown): boolean {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));
}

/**
 * Checks a literal (not a `$name`) against a port; returns why it does not fit, or null.
 */
export function checkLiteral(value: ArgJson, port: PortSpec): string | null {
  switch (port.type) {
    case 'number': {
      if (typeof value !== 'number' || !Number.isFinite(value)) return 'needs a number';
      if (port.integer === true && !Number.isInteger(value)) return 'needs an integer';
      if (port.min !== undefined && value < port.min) return `needs a number >= ${port.min}`;
      if (port.max !== undefined && value > port.max) return `needs a number <= ${port.max}`;
      return null;
    }
    case 'string': return typeof value === 'string' ? null : 'needs a string';
    case 'boolean': return typeof value === 'boolean' ? null : 'needs true or false';
    case 'actor': return typeof value === 'string' && value.length > 0 ? null : 'needs an actor id';
    case 'object': return typeof value === 'string' && value.length > 0 ? null : 'needs an object id';
    case 'point': return isPoint(value) ? null : 'needs a point [x, y, z]';
    case 'target':
      return isPoint(value) || (typeof value === 'string' && value.length > 0)
        ? null : 'needs a point [x, y, z], an actor id or an object id';
    case 'enum':
      return typeof value === 'string' && (port.values ?? []).includes(value)
        ? null : `needs one of ${(port.values ?? []).map((s) => JSON.stringify(s)).join(', ')}`;
    case 'numbers':
      return Array.isArray(value) && value.every((x) => typeof x === 'number' && Number.isFinite(x) && x >= 0)
        ? null : 'needs a list of numbers >= 0';
    case 'record':
      return value !== null && typeof value === 'object' && !Array.isArray(value) ? null : 'needs an object';
  }
}
