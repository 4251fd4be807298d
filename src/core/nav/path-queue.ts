/**
 * Path requests, spread over frames with a hard latency bound. Each agent has at most one
 * request waiting (asking again keeps its place). Requests are served first in, first out;
 * each frame serves the fewest requests that still lets every waiting request meet its
 * deadline (the frame it was made plus `latencyFrames`), and at least `minPerFrame`. So a
 * burst of requests is spread evenly over the latency window instead of landing on one
 * frame, and no request ever waits longer than `latencyFrames` frames.
 */

/** Options of the path queue. */
export interface PathQueueConfig {
  /** Every request is served within this many frames of being made (>= 1). */
  readonly latencyFrames: number;
  /** Requests served per frame when there are that many waiting. */
  readonly minPerFrame: number;
}

/** Defaults: served within 15 frames (0.25 s at 60 Hz), at least 4 a frame. */
export const pathQueueDefaults: PathQueueConfig = { latencyFrames: 15, minPerFrame: 4 };

/** The queue. Allocates nothing after creation. */
export interface PathQueue {
  /** Asks for a path for `agent` in frame `frame`; a waiting request keeps its place. */
  request(agent: number, frame: number): void;
  /** Drops the agent's waiting request, if any. */
  cancel(agent: number): void;
  /** True while the agent has a request waiting. */
  isWaiting(agent: number): boolean;
  /**
   * Serves this frame's share: calls serve(agent) for each request taken, oldest first;
   * returns how many were served. Allocates: no (when `serve` does not).
   */
  drain(frame: number, serve: (agent: number) => void): number;
  /** Requests waiting now. */
  readonly length: number;
  /** The most frames any served request has waited so far. */
  readonly maxWaitFrames: number;
}

/** Makes a queue for agents 0..capacity-1. */
export function createPathQueue(capacity: number, config: Partial<PathQueueConfig> = {}): PathQueue {
  const cfg = { ...pathQueueDefaults, ...config };
  const latency = Math.max(1, Math.floor(cfg.latencyFrames));
  const cap = Math.max(1, capacity);
  // A ring of agent indices with the frame each request was made.
  const ring = new Int32Array(cap);
  const madeAt = new Int32Array(cap);
  const waiting = new Uint8Array(cap);
  // 1 while the agent has an entry in the ring (a cancelled entry stays until it comes up).
  const inRing = new Uint8Array(cap);
  let head = 0, count = 0, maxWait = 0;

  const push = (agent: number, frame: number): void => {
    const k = (head + count) % cap;
    ring[k] = agent;
    madeAt[k] = frame;
    count++;
  };

  return {
    request(agent, frame) {
      if (waiting[agent] === 1) return;
      waiting[agent] = 1;
      // A cancelled entry still in the ring is revived in its (earlier) place.
      if (inRing[agent] === 0) {
        inRing[agent] = 1;
        push(agent, frame);
      }
    },
    cancel(agent) {
      // Lazy: the ring entry stays and is skipped when it comes up.
      waiting[agent] = 0;
    },
    isWaiting: (agent) => waiting[agent] === 1,
    drain(frame, serve) {
      // The smallest uniform rate that meets every deadline: max over positions q (1-based)
      // of q / (frames left to the deadline of the q-th request, this one included).
      let need = 0;
      for (let q = 1; q <= count; q++) {
        const k = (head + q - 1) % cap;
        const left = madeAt[k] + latency - frame + 1;
        const r = left <= 1 ? q : Math.ceil(q / left);
        if (r > need) need = r;
      }
      const quota = need > cfg.minPerFrame ? need : cfg.minPerFrame;
      let served = 0;
      while (count > 0 && served < quota) {
        const agent = ring[head];
        const made = madeAt[head];
        head = (head + 1) % cap;
        count--;
        inRing[agent] = 0;
        if (waiting[agent] === 0) continue; // cancelled
        waiting[agent] = 0;
        if (frame - made > maxWait) maxWait = frame - made;
        serve(agent);
        served++;
      }
      return served;
    },
    get length() { return count; },
    get maxWaitFrames() { return maxWait; },
  };
}
