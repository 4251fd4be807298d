/**
 * The one catalogue of user-facing diagnostic codes (STYLE.md rule 6). Every Diagnostic a
 * user sees carries a code from here; tests trigger each one. Add codes, never reuse them.
 */

/** How bad a diagnostic is: an error refuses the document, a warning does not. */
export type Severity = 'error' | 'warning' | 'info';

/** Catalogue entries: code -> severity and a one-line title. */
export const DIAGNOSTIC_CATALOGUE = {
  // pose dataflow graph (src/core/posegraph)
  'posegraph/schema': { severity: 'error', title: 'The document does not match the pose graph schema' },
  'posegraph/duplicate-node': { severity: 'error', title: 'Two nodes share an id' },
  'posegraph/unknown-node': { severity: 'error', title: 'An edge names a node that does not exist' },
  'posegraph/cycle': { severity: 'error', title: 'The graph has a cycle' },
  'posegraph/transformer-inputs': { severity: 'error', title: 'A transformer needs exactly one input' },
  'posegraph/generator-input': { severity: 'error', title: 'A generator takes no input' },
  'posegraph/missing-output': { severity: 'error', title: 'The graph has no output node' },
  'posegraph/second-output': { severity: 'error', title: 'The graph has more than one output node' },
  'posegraph/output-inputs': { severity: 'error', title: 'The output needs exactly one input' },
  'posegraph/output-edge': { severity: 'error', title: 'The output node cannot feed another node' },
  'posegraph/unknown-choreographer': { severity: 'error', title: 'Unknown choreographer type' },
  'posegraph/choreographer-params': { severity: 'error', title: 'Choreographer parameters do not match its schema' },
  'posegraph/unknown-param': { severity: 'error', title: 'A weight expression names an unknown parameter' },
  'posegraph/weight-syntax': { severity: 'error', title: 'A weight expression cannot be parsed' },
  'posegraph/unreachable': { severity: 'error', title: 'A node cannot reach the output' },
  'posegraph/blend-inputs': { severity: 'error', title: 'A blend needs at least one input' },
  'posegraph/duplicate-input-index': { severity: 'error', title: 'Two edges into a blend share an input index' },
  'posegraph/single-input': { severity: 'error', title: 'A filter or probe needs exactly one input' },
  'posegraph/unknown-filter': { severity: 'error', title: 'Unknown filter or probe type' },
  'posegraph/node-params': { severity: 'error', title: 'Filter or probe parameters do not match its schema' },
  'posegraph/unknown-joint': { severity: 'error', title: 'A joint name is not in the skeleton' },
  'posegraph/weight-ignored': { severity: 'warning', title: 'A weight on an edge that does not enter a blend is ignored' },
  'posegraph/additive-ignored': { severity: 'warning', title: 'Only an input of a blend can be additive' },
  // scene document (src/core/scene)
  'scene/schema': { severity: 'error', title: 'The document does not match the scene schema' },
  'scene/unknown-field': { severity: 'error', title: 'The document has a field its schema does not know (reported, never dropped)' },
  'scene/version': { severity: 'error', title: 'The document\'s schemaVersion is not one this version reads (newer, or not a version)' },
  'scene/unknown-reference': { severity: 'error', title: 'A scene entry names a character, tree or event the scene does not define' },
  'scene/duplicate-id': { severity: 'error', title: 'Two characters or character types share an id' },
  'scene/unknown-type': { severity: 'error', title: 'A character names a character type that does not exist' },
  // the runtime (src/runtime)
  'runtime/worker-restarted': { severity: 'warning', title: 'A pose worker was lost and restarted; its characters were restored from a checkpoint and replayed' },
  // share links and scene URLs (src/runtime/links)
  'link/format': { severity: 'error', title: 'The link is not a scene link of a known format version' },
  'link/encoding': { severity: 'error', title: 'The link text is not valid unpadded base64url' },
  'link/inflate': { severity: 'error', title: 'The link data does not inflate (corrupt or truncated)' },
  'link/too-large': { severity: 'error', title: 'The scene is larger than the link size limit' },
  'link/json': { severity: 'error', title: 'The scene text is not valid JSON' },
  'link/url': { severity: 'error', title: 'The scene URL is not an http(s) URL' },
  'link/fetch': { severity: 'error', title: 'The scene URL could not be fetched' },
  'link/remote-declined': { severity: 'warning', title: 'The user declined to fetch the remote assets the scene names' },
  // editor (src/editor)
  'editor/not-json': { severity: 'error', title: 'The file is not JSON; the current document is kept' },
  'editor/not-a-scene': { severity: 'error', title: 'The file is not an adapt-web scene or project; the current document is kept' },
  'editor/project-file': { severity: 'error', title: 'The project file is not a readable zip of a scene and its assets' },
  'editor/storage': { severity: 'warning', title: 'Autosave storage (IndexedDB) is not available; edits are not kept across reloads' },
  'editor/connection-refused': { severity: 'warning', title: 'The connection was refused: it would make the graph invalid' },
  'editor/local-assets': { severity: 'warning', title: 'The scene uses files that exist only on this machine; a link cannot carry them (save a project file)' },
  'editor/link-too-long': { severity: 'info', title: 'The scene is too large for a comfortable link; offered as a file instead' },
  // navigation (src/core/nav, src/nav-recast)
  'nav/empty-level': { severity: 'error', title: 'The level has no walkable geometry' },
  'nav/degenerate-level': { severity: 'error', title: 'The walkable geometry is degenerate (no area, bad indices, not finite)' },
  'nav/level-too-large': { severity: 'error', title: 'The level is too large for the cell size (the voxel grid would not fit in memory)' },
  'nav/mesh-unreadable': { severity: 'error', title: 'A walkable mesh could not be read' },
  'nav/mesh-unresolved': { severity: 'error', title: 'A walkable mesh file was not given to the navigation build' },
  'nav/build-failed': { severity: 'error', title: 'The navmesh build failed; the previous navmesh is kept' },
  'nav/stored-navmesh-invalid': { severity: 'warning', title: 'The navmesh stored in the scene could not be loaded; it was rebuilt from the geometry' },
  'nav/unknown-navigator': { severity: 'error', title: 'The scene names a navigator the host did not provide' },
  'nav/simple-ignores-meshes': { severity: 'warning', title: 'The simple navigator walks the ground rectangle only; meshes and off-mesh links are ignored' },
  'nav/obstacles-need-tilecache': { severity: 'error', title: 'Obstacles can change at run time only with build mode tilecache' },
  'nav/obstacle-failed': { severity: 'error', title: 'An obstacle could not be added to the tile cache' },
  'nav/crowd-full': { severity: 'error', title: 'The crowd holds no more agents' },
  'nav/start-off-mesh': { severity: 'warning', title: 'A character starts off the navmesh; it was placed on the nearest walkable point' },
  'nav/goal-moved': { severity: 'info', title: 'A goal off the navmesh was moved to the nearest reachable point' },
  'nav/goal-unreachable': { severity: 'warning', title: 'A goal is not reachable from where the character stands' },
  'nav/stuck': { severity: 'warning', title: 'A character made no progress toward its goal for too long and gave up' },
  // BVH motion import (src/assets/bvh)
  'bvh/too-large': { severity: 'error', title: 'The BVH text is larger than the size cap' },
  'bvh/missing-hierarchy': { severity: 'error', title: 'The BVH text does not start with HIERARCHY' },
  'bvh/syntax': { severity: 'error', title: 'The BVH hierarchy has a token where another was expected' },
  'bvh/truncated': { severity: 'error', title: 'The BVH text ends inside the hierarchy' },
  'bvh/too-deep': { severity: 'error', title: 'The BVH hierarchy nests joints deeper than the cap' },
  'bvh/too-many-joints': { severity: 'error', title: 'The BVH hierarchy has more joints than the cap' },
  'bvh/unknown-channel': { severity: 'error', title: 'A CHANNELS line names an unknown channel' },
  'bvh/not-a-number': { severity: 'error', title: 'A value that must be a number is not one' },
  'bvh/missing-motion': { severity: 'error', title: 'The BVH text has no MOTION section' },
  'bvh/bad-frame-header': { severity: 'error', title: 'The MOTION section lacks its Frames or Frame Time line' },
  'bvh/bad-frame-time': { severity: 'error', title: 'The frame time is not a positive number of seconds' },
  'bvh/no-frames': { severity: 'error', title: 'The MOTION section declares no frames' },
  'bvh/channel-count': { severity: 'error', title: 'A frame holds a different number of values than the hierarchy has channels' },
  'bvh/frame-count': { severity: 'error', title: 'The number of frames differs from the Frames line' },
  'bvh/duplicate-name': { severity: 'warning', title: 'Two BVH joints share a name; the later one was renamed' },
  'bvh/units': { severity: 'info', title: 'The unit of the BVH offsets, detected from the skeleton size' },
  'bvh/up-axis': { severity: 'info', title: 'The BVH skeleton is Z-up and was turned to Y-up' },
  'bvh/unusual-up-axis': { severity: 'warning', title: 'The BVH skeleton points neither along Y nor along Z; it was left as it is' },
  'bvh/end-sites': { severity: 'info', title: 'What became of the End Site leaves' },
  'bvh/humanoid-unmapped': { severity: 'warning', title: 'Core humanoid bones were not found among the BVH joint names' },
  'bvh/floor': { severity: 'info', title: 'The rest skeleton was placed as high as the motion\'s planted feet' },
  // retargeting and root motion (src/assets/retarget)
  'retarget/missing-hips': { severity: 'error', title: 'The source or target skeleton has no hips in its humanoid map' },
  'retarget/bad-clip': { severity: 'error', title: 'The clip has no frames or its arrays do not match its joints' },
  'retarget/clip-unbound': { severity: 'error', title: 'None of the clip joints is in the source skeleton' },
  'retarget/clip-joints-missing': { severity: 'warning', title: 'Some clip joints are not in the source skeleton and were ignored' },
  'retarget/bones-missing': { severity: 'info', title: 'Target bones the source lacks keep their rest rotation' },
  'retarget/no-legs': { severity: 'warning', title: 'Leg lengths are unknown; the hips motion is not scaled' },
  'retarget/rest-aligned': { severity: 'info', title: 'Bones whose rest directions differ between source and target were aligned' },
  'retarget/root-motion-no-hips': { severity: 'warning', title: 'The clip moves no hips translation; no root motion was extracted' },
  // glTF / GLB / VRM / VRMA import and bone mapping (src/assets/import)
  'import/failed': { severity: 'error', title: 'The file could not be imported for a reason the importer did not foresee' },
  'import/too-large': { severity: 'error', title: 'The file is larger than the size cap' },
  'import/not-gltf': { severity: 'error', title: 'The bytes are neither a GLB container nor glTF JSON' },
  'import/truncated': { severity: 'error', title: 'The GLB container ends before its declared length or chunks' },
  'import/bad-json': { severity: 'error', title: 'The glTF JSON cannot be parsed or is not a glTF 2.0 document' },
  'import/external-resource': { severity: 'error', title: 'A buffer lives in an external file, which import cannot read' },
  'import/bad-accessor': { severity: 'error', title: 'An accessor or buffer view points outside its buffer or has a wrong type' },
  'import/bad-hierarchy': { severity: 'error', title: 'The node hierarchy has a cycle, a node with two parents or a missing child' },
  'import/no-skin': { severity: 'error', title: 'The file has no skin, so no skeleton to import' },
  'import/bad-skin': { severity: 'error', title: 'A skin lists no joints or a joint that is not a node' },
  'import/too-many-joints': { severity: 'error', title: 'The skeleton has more joints than a SkeletonDef holds' },
  'import/bad-transform': { severity: 'error', title: 'A node transform is not finite' },
  'import/no-humanoid': { severity: 'error', title: 'The VRM animation declares no humanoid bones' },
  'import/vrm-unknown-node': { severity: 'error', title: 'The VRM humanoid map names a node that does not exist' },
  'import/vrm-duplicate-bone': { severity: 'error', title: 'The VRM humanoid map lists a bone twice' },
  'import/vrm-shared-node': { severity: 'error', title: 'The VRM humanoid map gives one node to two bones' },
  'import/vrm-unknown-bone': { severity: 'warning', title: 'The VRM humanoid map names a bone that is not a VRM bone; it was ignored' },
  'import/scale-ignored': { severity: 'warning', title: 'Scale animation channels were ignored (scale stays at rest)' },
  'import/weights-ignored': { severity: 'info', title: 'Morph-target weight channels were ignored' },
  'import/channel-skipped': { severity: 'warning', title: 'An animation channel was unreadable and was skipped' },
  'import/clip-skipped': { severity: 'warning', title: 'An animation could not be resampled and was skipped' },
  'import/empty-clip': { severity: 'info', title: 'An animation moves no skeleton joint and was left out' },
  'import/negative-scale': { severity: 'warning', title: 'A node has a mirroring (negative) scale, which a rotation cannot hold' },
  'import/name-rejected': { severity: 'warning', title: 'A joint named like a humanoid bone breaks the skeleton topology and was not mapped to it' },
  'import/foot-outside-chain': { severity: 'warning', title: 'A foot is not below its lower leg (an IK target?) but was mapped by name and position' },
  'import/side-mismatch': { severity: 'warning', title: 'Joints named left sit on the character\'s right side' },
  'import/not-humanoid': { severity: 'warning', title: 'The skeleton is not a humanoid; it keeps its own clips but maps no humanoid bones' },
  'import/humanoid-incomplete': { severity: 'info', title: 'Core humanoid bones could not be mapped' },
  'import/reoriented': { severity: 'info', title: 'The skeleton was turned to stand +Y up and face +Z' },
  'import/rescaled': { severity: 'info', title: 'The standing height was implausible (or overridden) and was rescaled' },
  // any supported file by its extension, and one character's clip library from many files (src/assets/merge)
  'merge/unsupported-file': { severity: 'error', title: 'The file type is not one the importers read' },
  'merge/unknown-clip': { severity: 'error', title: 'The file has no clip of that name, or no clip at all' },
  'merge/file-failed': { severity: 'warning', title: 'A file could not be imported; its clips were left out of the library' },
  'merge/no-clips': { severity: 'warning', title: 'A file brought no clips to the library' },
  'merge/not-humanoid': { severity: 'warning', title: 'A file\'s skeleton differs from the character\'s and does not map as a humanoid; its clips were left out' },
  'merge/clip-failed': { severity: 'warning', title: 'A clip could not be retargeted onto the character and was left out' },
  'merge/retargeted': { severity: 'info', title: 'A file\'s clips were retargeted onto the character\'s skeleton by the humanoid mapping' },
  'merge/clip-renamed': { severity: 'info', title: 'A clip\'s name was taken by an earlier clip; it was renamed' },
  // FBX import through three.js's FBXLoader (src/assets/fbx)
  'fbx/unreadable': { severity: 'error', title: 'The FBX file could not be parsed' },
  'fbx/truncated': { severity: 'error', title: 'The FBX file ends before its records or blocks do (cut short)' },
  'fbx/no-bones': { severity: 'error', title: 'The FBX file has no bones, so no skeleton to import' },
  'fbx/units': { severity: 'info', title: 'The unit scale read from the FBX file' },
  'fbx/textures-skipped': { severity: 'info', title: 'Textures and images in the FBX file were not loaded (import reads the skeleton and clips)' },
  // choreographers at run time (src/core/coordinator, src/choreographers)
  'coordinator/choreographer-threw': { severity: 'error', title: 'A choreographer or filter threw; only its character is affected: it keeps its last good pose' },
  'coordinator/non-finite-pose': { severity: 'error', title: 'A choreographer produced a NaN or infinite pose; its character keeps its last good pose' },
  'choreographer/unknown-message': { severity: 'warning', title: 'A message type the choreographer does not accept was refused' },
  'choreographer/bad-message': { severity: 'warning', title: 'A message whose data does not match its schema (a NaN or infinite target, a wrong type) was refused' },
  'choreographer/unknown-clip': { severity: 'warning', title: 'A clip is not in the character\'s library; the choreographer reports failure' },
  'choreographer/no-face-rig': { severity: 'info', title: 'The character has no face rig (no jaw, eyes or expression morph targets); the face choreographer does nothing' },
  'choreographer/missing-joints': { severity: 'warning', title: 'The skeleton lacks joints a choreographer needs; it passes its input through' },
  'choreographer/physics-unavailable': { severity: 'warning', title: 'The physics engine was not given to the registry; the physical reaction passes its input through' },
  // capability bindings of a character type (src/core/character)
  'capability/unknown': { severity: 'warning', title: 'The character has no capability of that name' },
  'capability/bad-argument': { severity: 'warning', title: 'A capability argument is missing or of the wrong type' },
  'capability/unknown-node': { severity: 'error', title: 'A capability binding names a choreographer node the pose graph does not have' },
  'capability/unknown-message': { severity: 'error', title: 'A capability binding sends a message its choreographer does not accept' },
  'capability/unknown-param': { severity: 'error', title: 'A capability binding moves a parameter the pose graph does not have' },
  'capability/unknown-arg': { severity: 'error', title: 'A capability binding uses an argument it does not declare' },
  // behavior trees, the Body and Actor layers (src/behavior)
  'behavior/schema': { severity: 'error', title: 'The document does not match the behavior tree schema' },
  'behavior/unknown-node': { severity: 'error', title: 'A tree node names a node type the registry does not have' },
  'behavior/bad-argument': { severity: 'error', title: 'A node argument is missing or of the wrong type' },
  'behavior/unbound-param': { severity: 'error', title: 'A $name refers to a parameter the tree does not declare' },
  'behavior/recursive-subtree': { severity: 'error', title: 'A subtree calls itself, directly or through others' },
  'behavior/unknown-subtree': { severity: 'error', title: 'A subtree call names a tree that does not exist' },
  'behavior/leaf-children': { severity: 'error', title: 'A leaf or decorator has the wrong number of children' },
  'behavior/unknown-actor': { severity: 'error', title: 'A tree refers to an actor that is not in the scene' },
  'behavior/unknown-object': { severity: 'error', title: 'A tree refers to an object that is not in the scene' },
  'behavior/unknown-clip': { severity: 'error', title: 'A tree refers to a clip the actor\'s library does not have' },
  'body/conflict': { severity: 'warning', title: 'Sitting and navigating exclude each other; the request was refused' },
  'body/unknown-capability': { severity: 'warning', title: 'The character type binds no such capability' },
} as const satisfies Record<string, { severity: Severity; title: string }>;

/** A code from the catalogue. */
export type DiagnosticCode = keyof typeof DIAGNOSTIC_CATALOGUE;

/** What a user must see: a code, its severity, where it is (a JSON path) and a message. */
export interface Diagnostic {
  readonly code: DiagnosticCode;
  readonly severity: Severity;
  /** JSON path into the document, e.g. ["nodes", 3, "choreographer"] or ["edges", 2]. */
  readonly path: readonly (string | number)[];
  readonly message: string;
}

/** Builds a diagnostic with the catalogue's severity for `code`. */
export function diagnostic(code: DiagnosticCode, path: readonly (string | number)[], message: string): Diagnostic {
  return { code, severity: DIAGNOSTIC_CATALOGUE[code].severity, path, message };
}

/** True when any diagnostic is an error. */
export function hasErrors(diagnostics: readonly Diagnostic[]): boolean {
  return diagnostics.some((d) => d.severity === 'error');
}

/**
 * A diagnostic's path as a JSON path (RFC 9535 normalized form, dot names where they are
 * plain identifiers): `$.characters[2].type`, `$['odd key']`, `$` for the empty path.
 */
export function jsonPath(path: readonly (string | number)[]): string {
  let out = '$';
  for (const p of path) {
    if (typeof p === 'number') out += `[${p}]`;
    else if (/^[A-Za-z_][A-Za-z0-9_]*$/.test(p)) out += `.${p}`;
    else out += `['${p.replace(/\\/g, '\\\\').replace(/'/g, "\\'")}']`;
  }
  return out;
}
