/**
 * Colours a canvas by the monitor's statuses: each tree node gets its status (idle grey,
 * running yellow, success green, failure red, halting orange: the CSS classes
 * `bt-status-*`) and the running path from the root is marked on nodes and edges
 * (`bt-running-path`, animated edges). Returns new node and edge objects; the flow given is
 * only read, so the layout need not be redone while a time slider moves.
 */
import { HEADER_ID, type BehaviorFlow, type BehaviorFlowEdge, type BehaviorFlowNode } from './flow-types.ts';
import { runningPath, type NodeStatusMap } from './status-log.ts';

function withClass(base: string | undefined, add: string): string {
  const kept = (base ?? '').split(' ').filter((c) => c !== '' && !c.startsWith('bt-status-') && c !== 'bt-running-path');
  return [...kept, ...add.split(' ').filter((c) => c !== '')].join(' ');
}

/** The flow with `statuses` (node key -> status) shown; nodes the map lacks are idle. */
export function withStatuses(flow: BehaviorFlow, statuses: NodeStatusMap): BehaviorFlow {
  const path = new Set(runningPath(statuses));
  const nodes: BehaviorFlowNode[] = flow.nodes.map((n) => {
    if (n.type !== 'behaviorNode') return n;
    const status = statuses[n.id] ?? 'idle';
    const onPath = path.has(n.id);
    return {
      ...n,
      className: withClass(n.className, `bt-status-${status}${onPath ? ' bt-running-path' : ''}`),
      data: { ...n.data, status, onRunningPath: onPath },
    };
  });
  const edges: BehaviorFlowEdge[] = flow.edges.map((e) => {
    const onPath = path.has(e.target) && (e.source === HEADER_ID || path.has(e.source));
    return { ...e, animated: onPath, className: onPath ? 'bt-edge-running' : undefined };
  });
  return { nodes, edges };
}
