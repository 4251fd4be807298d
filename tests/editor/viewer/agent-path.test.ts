import { describe, expect, it } from 'vitest';
import { createNavAgents, NAV_ARRIVED, NAV_MOVING, NAV_WAITING } from '../../../src/core/nav/index.ts';
import { agentPathPoints, agentTarget } from '../../../src/editor/viewer/agent-path.ts';

/** Two agents with paths of up to 4 corners; agent 1 walks from (0,0,0) along three corners, at corner 1. */
function makeAgents() {
  const a = createNavAgents(2, 4);
  a.n = 2;
  a.active.fill(1);
  a.status[1] = NAV_MOVING;
  a.pos.set([0.5, 0, 0.1], 3);
  a.goal.set([4, 0, 2], 3);
  a.corners.set([0, 0, 0, 1, 0, 0, 1, 0, 2, 4, 0, 2], 3 * 4);
  a.nCorners[1] = 4;
  a.cursor[1] = 1;
  return a;
}

describe('an agent path for the paths overlay', () => {
  it('runs from the agent through the corners it has not reached yet', () => {
    const out = new Float32Array(15);
    expect(agentPathPoints(makeAgents(), 1, out)).toBe(4);
    expect([...out.subarray(0, 12)]).toEqual([0.5, 0, 0.10000000149011612, 1, 0, 0, 1, 0, 2, 4, 0, 2]);
  });

  it('has the current goal as its target while the agent walks or waits for its path', () => {
    const a = makeAgents();
    const t = new Float32Array(3);
    expect(agentTarget(a, 1, t)).toBe(true);
    expect([...t]).toEqual([4, 0, 2]);
    a.status[1] = NAV_WAITING;
    expect(agentTarget(a, 1, t)).toBe(true);
  });

  it('is empty for an agent that stands or has arrived', () => {
    const a = makeAgents();
    expect(agentPathPoints(a, 0, new Float32Array(15))).toBe(0);
    expect(agentTarget(a, 0, new Float32Array(3))).toBe(false);
    a.status[1] = NAV_ARRIVED;
    expect(agentPathPoints(a, 1, new Float32Array(15))).toBe(0);
    expect(agentTarget(a, 1, new Float32Array(3))).toBe(false);
  });
});
