/**
 * The editor's document model, free of React: change objects and undo/redo across the whole
 * scene document, the zustand document store, open/new/save, project files with their
 * assets, share links, and autosave with recovery. See README.md.
 */
export { applyChange, completeChange, invertChange, valueAt, type Change, type ChangeOp, type DocPath, type PathKey } from './change.ts';
export { applyTransaction, invertChanges, replayChanges, type AppliedTransaction, type Transaction } from './transaction.ts';
export {
  DEFAULT_HISTORY_CAP, canRedo, canUndo, commitTransaction, createHistory, historyLabels, redo, redoLabel, revision, undo, undoLabel,
  type History, type HistoryEntry, type HistoryState,
} from './history.ts';
export { posegraphEdgeIds, selectionExists, type SceneSelectionKind, type Selection } from './selection.ts';
export { sceneValidator, type DocumentValidator } from './validator.ts';
export { createDocumentStore, type DocumentState, type DocumentStore, type DocumentStoreOptions, type ReplaceReason } from './store.ts';
export { serializeScene, stableStringify } from './serialize.ts';
export { openInto, openText, openValue, type OpenResult } from './open-scene.ts';
export { newScene } from './new-scene.ts';
export { ASSET_URL_PREFIX, isLocalAssetUrl, localAssetNames, localAssetRefs, type LocalAssetRef } from './local-assets.ts';
export { MAX_PROJECT_BYTES, PROJECT_ASSETS_FOLDER, PROJECT_SCENE_ENTRY, isAssetName, openProject, saveProject, type ProjectOpenResult } from './project-file.ts';
export { looksLikeZip, openFile } from './open-file.ts';
export { MAX_SHARE_LINK_BYTES, localAssetsWarning, shareScene, type ShareResult } from './share.ts';
export { AUTOSAVE_DELAY_MS, createAutosave, type Autosave, type AutosaveOptions, type AutosaveTimer, type Recovery } from './autosave.ts';
export { AUTOSAVE_STORE_NAME, EDITOR_DB_NAME } from './autosave-db.ts';
