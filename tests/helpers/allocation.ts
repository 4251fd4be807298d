/**
 * Measuring allocations with V8's sampling heap profiler, which (with the collected-objects
 * flags) also records short-lived objects that a heapUsed delta would miss.
 */
import { Session } from 'node:inspector/promises';

/** One sampled allocation site: function, script and the bytes sampled there. */
export interface AllocationSite {
  readonly functionName: string;
  readonly url: string;
  readonly line: number;
  readonly bytes: number;
}

interface ProfileNode {
  callFrame: { functionName: string; url: string; lineNumber: number };
  selfSize: number;
  children: ProfileNode[];
}

/**
 * Runs `work` under the sampling heap profiler (one sample per `intervalBytes` allocated on
 * average) and returns every site with sampled bytes, largest first.
 */
export async function sampleAllocations(work: () => void, intervalBytes = 256): Promise<AllocationSite[]> {
  const session = new Session();
  session.connect();
  try {
    await session.post('HeapProfiler.enable');
    await session.post('HeapProfiler.startSampling', {
      samplingInterval: intervalBytes,
      includeObjectsCollectedByMajorGC: true,
      includeObjectsCollectedByMinorGC: true,
    });
    work();
    const { profile } = (await session.post('HeapProfiler.stopSampling')) as { profile: { head: ProfileNode } };
    const sites: AllocationSite[] = [];
    const walk = (node: ProfileNode): void => {
      if (node.selfSize > 0) {
        sites.push({ functionName: node.callFrame.functionName, url: node.callFrame.url, line: node.callFrame.lineNumber + 1, bytes: node.selfSize });
      }
      for (const child of node.children) walk(child);
    };
    walk(profile.head);
    return sites.sort((a, b) => b.bytes - a.bytes);
  } finally {
    await session.post('HeapProfiler.disable').catch(() => undefined);
    session.disconnect();
  }
}
