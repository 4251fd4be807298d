/**
 * The scene the editor runs, made from the document being edited: every character type's
 * pose graph replaced by its effective graph (the editor's solo and mute applied, see
 * src/editor/posegraph/effective-graph.ts), then validated as any scene is. And the keys that
 * tell the runner what an edit changed: `runtimeKey` ignores what the runtime never reads
 * (title, description, camera, pose graph layout), `structureKey` also ignores the pose
 * graphs' parameter defaults, so an edit that moved only a default (a slider) can go
 * straight to the running coordinators instead of re-simulating.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import type { TreeLibrary } from '../../behavior/tree/index.ts';
import { validateSceneDocument, type SceneDocument, type SceneValidationOptions } from '../../runtime/scene/index.ts';
import { stableStringify } from '../document/index.ts';
import { effectiveGraph } from '../posegraph/index.ts';

/** The outcome of preparing a document to run. */
export type RunnableScene =
  | { readonly ok: true; readonly scene: SceneDocument; readonly library: TreeLibrary; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** One pose graph parameter default of one character type. */
export interface ParamDefault {
  readonly typeId: string;
  readonly name: string;
  readonly value: number;
}

type Json = { [key: string]: unknown };

const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

/** The graph the runtime runs (solo and mute applied); a graph effectiveGraph cannot read is kept as it is. */
function runtimeGraph(graph: unknown): unknown {
  if (!isObject(graph) || !Array.isArray(graph.nodes) || !Array.isArray(graph.edges)) return graph;
  try {
    return effectiveGraph(graph as unknown as PoseGraphDef);
  } catch {
    // mid-edit nonsense: validation reports it
    return graph;
  }
}

/** The document with every character type's pose graph as the runtime should run it. */
export function runnableDocument(doc: SceneDocument): SceneDocument {
  const types = (doc as unknown as Json).characterTypes;
  if (!Array.isArray(types)) return doc;
  return {
    ...doc,
    characterTypes: types.map((t: unknown) => (isObject(t) && 'posegraph' in t ? { ...t, posegraph: runtimeGraph(t.posegraph) } : t)),
  } as SceneDocument;
}

/** Validates the runnable form of `doc`: a scene and its tree library, or the errors. */
export function prepareRunnable(doc: SceneDocument, validation: SceneValidationOptions): RunnableScene {
  const v = validateSceneDocument(runnableDocument(doc), validation);
  return v.ok ? { ok: true, scene: v.scene, library: v.library, diagnostics: v.diagnostics } : { ok: false, diagnostics: v.diagnostics };
}

/** The document without what the runtime never reads; `withoutDefaults` also zeroes parameter defaults. */
function runtimeView(doc: SceneDocument, withoutDefaults: boolean): unknown {
  const { title: _t, description: _d, camera: _c, ...rest } = runnableDocument(doc) as unknown as Json;
  const types = Array.isArray(rest.characterTypes) ? rest.characterTypes : [];
  return {
    ...rest,
    characterTypes: types.map((t: unknown) => {
      if (!isObject(t) || !isObject(t.posegraph)) return t;
      const { layout: _l, ...graph } = t.posegraph;
      if (withoutDefaults && isObject(graph.params)) {
        const params = graph.params;
        graph.params = Object.fromEntries(Object.keys(params).map((k) => [k, isObject(params[k]) ? { ...params[k], default: 0 } : params[k]]));
      }
      return { ...t, posegraph: graph };
    }),
  };
}

/** Equal for two documents exactly when they run the same (see the file comment). */
export function runtimeKey(doc: SceneDocument): string {
  return stableStringify(runtimeView(doc, false), 0);
}

/** Equal for two documents when they run the same but for pose graph parameter defaults. */
export function structureKey(doc: SceneDocument): string {
  return stableStringify(runtimeView(doc, true), 0);
}

/** Every pose graph parameter default of every character type. */
export function paramDefaults(doc: SceneDocument): ParamDefault[] {
  const out: ParamDefault[] = [];
  for (const t of doc.characterTypes) {
    const params = t.posegraph?.params ?? {};
    for (const name of Object.keys(params)) out.push({ typeId: t.id, name, value: params[name].default });
  }
  return out;
}

/** The defaults of `next` that differ from those of `prev` (same structure assumed). */
export function changedParamDefaults(prev: SceneDocument, next: SceneDocument): ParamDefault[] {
  const before = new Map(paramDefaults(prev).map((p) => [`${p.typeId}\u0000${p.name}`, p.value] as const));
  return paramDefaults(next).filter((p) => before.get(`${p.typeId}\u0000${p.name}`) !== p.value);
}
