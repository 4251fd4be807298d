/** The standard filter and probe node types every registry starts from. */
import { distanceProbeType } from './distance-probe.ts';
import { jointLimitFilterType } from './joint-limit-filter.ts';
import { smoothFilterType } from './smooth-filter.ts';

export * from './distance-probe.ts';
export * from './joint-limit-filter.ts';
export * from './smooth-filter.ts';

/** The standard filters: jointLimit and smooth. */
export const standardFilterTypes = [jointLimitFilterType, smoothFilterType] as const;
/** The standard probes: distance. */
export const standardProbeTypes = [distanceProbeType] as const;
