/**
 * The editor area under the viewer: tabs for the pose graph of the chosen character type
 * and for behavior trees and events (with the monitor). Only the open tab is mounted.
 */
import { BehaviorPanel } from './behavior-panel.tsx';
import { PoseGraphPanel } from './posegraph-panel.tsx';
import { useApp, useUi } from './session-context.ts';
import type { EditorTab } from './ui-state.ts';

const TABS: readonly { readonly tab: EditorTab; readonly label: string }[] = [
  { tab: 'posegraph', label: 'Pose graph' },
  { tab: 'behavior', label: 'Behavior & events' },
];

/** The tabbed editor area. */
export function EditorArea() {
  const { ui } = useApp();
  const tab = useUi((s) => s.tab);
  const characterType = useUi((s) => s.characterType);
  return (
    <section className="ed-area" data-testid="editor-area">
      <div className="ed-tabs" role="tablist">
        {TABS.map((t) => (
          <button key={t.tab} type="button" role="tab" aria-selected={tab === t.tab} className={tab === t.tab ? 'ed-tab ed-tab-on' : 'ed-tab'}
            data-testid={`tab-${t.tab}`} onClick={() => ui.getState().setTab(t.tab)}>
            {t.label}{t.tab === 'posegraph' && characterType !== null ? `: ${characterType}` : ''}
          </button>
        ))}
      </div>
      <div className="ed-tab-body" role="tabpanel">
        {tab === 'posegraph' ? <PoseGraphPanel /> : <BehaviorPanel />}
      </div>
    </section>
  );
}
