/**
 * The node library of DESIGN.md section 7 as a registry of node type specs. Each spec
 * declares statically its category, its child count, its ports and a one-line description
 * (what the editor's palette shows) beside the behavior the runner calls. A registry is an
 * object passed in, never a module singleton: `createNodeRegistry()` builds a fresh one.
 */
import {
  parallelBehavior, raceBehavior, selectorBehavior, sequenceBehavior,
  weightedSelectorBehavior, weightedSequenceBehavior,
} from './composites.ts';
import {
  forceFailureBehavior, forceSuccessBehavior, invertBehavior, loopBehavior, subtreeBehavior, timeoutBehavior,
} from './decorators.ts';
import { conditionBehavior, sayBehavior, taskBehavior, waitBehavior } from './leaves.ts';
import type { NodeBehavior } from './node-behavior.ts';
import type { PortSpec } from './ports.ts';

/** Composites take any number of children, decorators exactly one, leaves none. */
export type NodeCategory = 'composite' | 'decorator' | 'leaf';

/** One node type. */
export interface NodeTypeSpec {
  readonly type: string;
  readonly category: NodeCategory;
  /** One line for the palette. */
  readonly description: string;
  /** Arguments by name. */
  readonly ports: { readonly [name: string]: PortSpec };
  /** The capability a task leaf starts through the TaskRunner, if any. */
  readonly capability?: string;
  /**
   * True for the subtree call: a leaf in the document (its `tree` and `args` are checked
   * against the callee); once instantiated, the callee's root is its one child.
   */
  readonly isSubtree?: boolean;
  readonly behavior: NodeBehavior;
}

/** Node types by type name. */
export type NodeTypeRegistry = { readonly [type: string]: NodeTypeSpec };

/** The JSON-only part of a spec, for the editor's palette. */
export interface PaletteEntry {
  readonly type: string;
  readonly category: NodeCategory;
  readonly description: string;
  readonly ports: { readonly [name: string]: PortSpec };
  /** 0 for leaves, 1 for decorators, 'n' for composites. */
  readonly children: 0 | 1 | 'n';
  readonly capability?: string;
}

/** The number of children a category needs. */
export function childCount(category: NodeCategory): 0 | 1 | 'n' {
  return category === 'leaf' ? 0 : category === 'decorator' ? 1 : 'n';
}

/** The palette entries of a registry, sorted by category then type. */
export function paletteEntries(registry: NodeTypeRegistry): PaletteEntry[] {
  const rank = { composite: 0, decorator: 1, leaf: 2 } as const;
  return Object.values(registry)
    .map((s) => ({
      type: s.type, category: s.category, description: s.description, ports: s.ports,
      children: childCount(s.category),
      ...(s.capability !== undefined ? { capability: s.capability } : {}),
    }))
    .sort((a, b) => rank[a.category] - rank[b.category] || (a.type < b.type ? -1 : a.type > b.type ? 1 : 0));
}

const actorPort: PortSpec = { type: 'actor', description: 'The actor who does it (default: the tree\'s owner)' };
const targetPort: PortSpec = { type: 'target', required: true, description: 'A point, an actor or an object' };

function composite(type: string, description: string, behavior: NodeBehavior, ports: NodeTypeSpec['ports'] = {}): NodeTypeSpec {
  return { type, category: 'composite', description, ports, behavior };
}

function decorator(type: string, description: string, behavior: NodeBehavior, ports: NodeTypeSpec['ports'] = {}): NodeTypeSpec {
  return { type, category: 'decorator', description, ports, behavior };
}

function action(type: string, capability: string, description: string, ports: NodeTypeSpec['ports']): NodeTypeSpec {
  return { type, category: 'leaf', description, ports: { ...ports, actor: actorPort }, capability, behavior: taskBehavior(capability) };
}

const weightsPort: PortSpec = { type: 'numbers', description: 'One weight >= 0 per child (default: equal)' };

/** The node library of DESIGN.md section 7, as a fresh registry. */
export function createNodeRegistry(): NodeTypeRegistry {
  const specs: NodeTypeSpec[] = [
    composite('sequence', 'Runs children in order; fails at the first failure', sequenceBehavior),
    composite('selector', 'Tries children in order; succeeds at the first success (fallback)', selectorBehavior),
    composite('parallel', 'Runs all children at once; policy all: all must succeed, any: one success suffices', parallelBehavior, {
      policy: { type: 'enum', values: ['all', 'any'], required: true, description: 'all or any' },
    }),
    composite('race', 'Runs all children at once; the first to finish wins and the others are terminated', raceBehavior),
    composite('weightedSelector', 'A selector over a random order drawn by weight', weightedSelectorBehavior, { weights: weightsPort }),
    composite('weightedSequence', 'A sequence over a random order drawn by weight', weightedSequenceBehavior, { weights: weightsPort }),
    decorator('loop', 'Repeats its child count times (forever without a count); a failure ends it', loopBehavior, {
      count: { type: 'number', integer: true, min: 1, max: 1e9, description: 'Successes needed; omit for forever' },
    }),
    decorator('invert', 'Swaps success and failure', invertBehavior),
    decorator('forceSuccess', 'Succeeds whenever its child finishes', forceSuccessBehavior),
    decorator('forceFailure', 'Fails whenever its child finishes', forceFailureBehavior),
    decorator('timeout', 'Fails and terminates its child after a number of simulated seconds', timeoutBehavior, {
      duration: { type: 'number', required: true, min: 0, max: 1e6, description: 'Simulated seconds' },
    }),
    {
      type: 'wait', category: 'leaf', description: 'Succeeds after a number of simulated seconds', behavior: waitBehavior,
      ports: { duration: { type: 'number', required: true, min: 0, max: 1e6, description: 'Simulated seconds' } },
    },
    {
      type: 'condition', category: 'leaf', description: 'Tests a named predicate from the condition registry', behavior: conditionBehavior,
      ports: {
        name: { type: 'string', required: true, description: 'The condition\'s name' },
        args: { type: 'record', description: 'The condition\'s arguments' },
        actor: actorPort,
      },
    },
    {
      type: 'say', category: 'leaf', description: 'Says a text for a duration (default from its length)', capability: 'Say', behavior: sayBehavior,
      ports: {
        text: { type: 'string', required: true, description: 'What to say' },
        duration: { type: 'number', min: 0, max: 600, description: 'Seconds (default: from the text\'s length)' },
        actor: actorPort,
      },
    },
    action('goTo', 'GoTo', 'Walks to a target', { target: targetPort }),
    action('sitDown', 'SitDown', 'Sits down (on a seat point when given)', { seat: { type: 'point', description: 'Where to sit' } }),
    action('standUp', 'StandUp', 'Stands up', {}),
    action('gazeAt', 'GazeAt', 'Looks at a target', { target: targetPort }),
    action('reachFor', 'ReachFor', 'Reaches for a target', { target: targetPort }),
    action('gesture', 'Gesture', 'Plays a gesture clip', { name: { type: 'string', required: true, clip: true, description: 'The gesture clip' } }),
    action('face', 'Face', 'Turns to face a target', { target: targetPort }),
    action('jump', 'Jump', 'Jumps to a point', { target: { type: 'point', required: true, description: 'Where to land' } }),
    action('useAffordance', 'UseAffordance', 'Uses an affordance of a smart object', {
      object: { type: 'object', required: true, description: 'The smart object' },
      affordance: { type: 'string', required: true, description: 'The affordance\'s name (sit, open, handOver, ...)' },
    }),
    {
      type: 'subtree', category: 'leaf', description: 'Runs another tree with arguments bound to its parameters',
      behavior: subtreeBehavior, isSubtree: true,
      ports: {
        tree: { type: 'string', required: true, description: 'The callee tree\'s id' },
        args: { type: 'record', description: 'Values for the callee\'s parameters' },
      },
    },
  ];
  const out: { [type: string]: NodeTypeSpec } = {};
  for (const s of specs) out[s.type] = s;
  return out;
}
