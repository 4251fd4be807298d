/**
 * Validation of smart objects: the schema (each zod issue a `behavior/schema` diagnostic at
 * its path), unique ids, then each affordance: its start and every transition name a state,
 * every `$` reference resolves (`behavior/bad-argument`), a seat affordance on an object
 * with seats, a slot affordance on an object with a capacity.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { checkReference } from './expr.ts';
import { SmartObjectSchema, type AffordanceDef, type SmartObject } from './schema.ts';

type Path = (string | number)[];

/** The outcome: the valid objects (in document order) and every diagnostic. */
export interface SmartObjectValidation {
  readonly ok: boolean;
  readonly objects: readonly SmartObject[];
  readonly diagnostics: readonly Diagnostic[];
}

function targets(s: AffordanceDef['states'][string]): [string, string][] {
  if ('do' in s) return [['onSuccess', s.onSuccess], ['onFailure', s.onFailure]];
  if ('wait' in s) return [['then', s.then], ['onTimeout', s.onTimeout]];
  if ('set' in s) return [['then', s.then]];
  return [];
}

/** The diagnostics of one parsed object's affordances. */
export function checkAffordances(o: SmartObject, path: Path): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const [name, a] of Object.entries(o.affordances)) {
    const ap = [...path, 'affordances', name];
    if (!Object.hasOwn(a.states, a.start)) out.push(diagnostic('behavior/bad-argument', [...ap, 'start'], `affordance "${name}" starts at "${a.start}", which is not a state`));
    if (a.reserve === 'slot' && o.capacity === undefined) out.push(diagnostic('behavior/bad-argument', [...ap, 'reserve'], `affordance "${name}" reserves a slot but "${o.id}" has no capacity`));
    for (const [sn, s] of Object.entries(a.states)) {
      const sp = [...ap, 'states', sn];
      for (const [field, t] of targets(s)) {
        if (!Object.hasOwn(a.states, t)) out.push(diagnostic('behavior/bad-argument', [...sp, field], `state "${sn}" goes to "${t}", which is not a state of "${name}"`));
      }
      if ('do' in s) {
        for (const [k, v] of Object.entries(s.args)) {
          const why = checkReference(o, a.reserve === 'seat', v);
          if (why !== null) out.push(diagnostic('behavior/bad-argument', [...sp, 'args', k], why));
        }
      }
      if ('wait' in s && !Object.hasOwn(o.state, s.wait.key)) out.push(diagnostic('behavior/bad-argument', [...sp, 'wait', 'key'], `"${o.id}" has no state "${s.wait.key}"`));
      if ('set' in s) {
        for (const k of Object.keys(s.set)) if (!Object.hasOwn(o.state, k)) out.push(diagnostic('behavior/bad-argument', [...sp, 'set', k], `"${o.id}" has no state "${k}"`));
      }
    }
  }
  return out;
}

/** Validates a list of smart object documents; an invalid one is left out of `objects`. */
export function validateSmartObjects(docs: readonly unknown[]): SmartObjectValidation {
  const objects: SmartObject[] = [];
  const diagnostics: Diagnostic[] = [];
  const ids = new Set<string>();
  for (let i = 0; i < docs.length; i++) {
    const parsed = SmartObjectSchema.safeParse(docs[i]);
    if (!parsed.success) {
      for (const issue of parsed.error.issues) {
        const p: Path = [i, ...issue.path.map((k) => (typeof k === 'number' ? k : String(k)))];
        diagnostics.push(diagnostic('behavior/schema', p, `${p.join('.')}: ${issue.message}`));
      }
      continue;
    }
    const o = parsed.data;
    if (ids.has(o.id)) { diagnostics.push(diagnostic('behavior/schema', [i, 'id'], `two objects have the id "${o.id}"`)); continue; }
    const own = checkAffordances(o, [i]);
    diagnostics.push(...own);
    if (own.length > 0) continue;
    ids.add(o.id);
    objects.push(o);
  }
  return { ok: diagnostics.length === 0, objects, diagnostics };
}
