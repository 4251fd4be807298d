/**
 * What a character's face offers the face choreographer, found once at bind time: a jaw and
 * eye joints among its joints, and morph targets for blinking, an open mouth and named
 * expressions (matched case-insensitively, ignoring separators: "EyeBlink_L" ~ "eyeblinkl").
 */
import type { SkeletonDef } from '../../core/skeleton/index.ts';

/** Morph names (normalized) that open the mouth: VRM's aa, ARKit's jawOpen, mouthOpen, A. */
const MOUTH_NAMES = ['aa', 'a', 'mouthopen', 'jawopen', 'visemeaa', 'mouthaa', 'vrcvaa'];
/** Expression names a face rig is recognised by (VRM presets, VRM 0.x names, common ones). */
const EXPRESSION_NAMES = ['angry', 'surprised', 'sad', 'happy', 'relaxed', 'joy', 'sorrow', 'fun', 'smile', 'neutral', 'fear', 'disgust'];

/** A name lower-cased with every non-alphanumeric dropped. */
export function normalizeFaceName(name: string): string {
  return name.toLowerCase().replace(/[^a-z0-9]/g, '');
}

/** The face rig of a character (joint indices, -1 when absent; morph indices into morphWeights). */
export interface FaceRig {
  readonly jaw: number;
  readonly leftEye: number;
  readonly rightEye: number;
  readonly blink: Int16Array;
  readonly mouth: Int16Array;
  /** Morphs that look like expressions (for recognising a face rig). */
  readonly expressions: Int16Array;
  /** Normalized morph names, for matching expression messages. */
  readonly normalized: readonly string[];
  readonly any: boolean;
}

/** Finds the face rig among the masked joints and the morph targets. Bind-time: allocates. */
export function findFaceRig(skeleton: SkeletonDef, mask: Uint8Array, morphTargets: readonly string[]): FaceRig {
  const bone = (name: 'jaw' | 'leftEye' | 'rightEye'): number => {
    const j = skeleton.humanoid[name];
    return j !== undefined && mask[j] === 1 ? j : -1;
  };
  const normalized = morphTargets.map(normalizeFaceName);
  const blink: number[] = [], mouth: number[] = [], expressions: number[] = [];
  normalized.forEach((n, i) => {
    if (n.includes('blink') || n === 'eyesclosed' || n === 'eyeclosed') blink.push(i);
    else if (MOUTH_NAMES.includes(n)) mouth.push(i);
    else if (EXPRESSION_NAMES.includes(n)) expressions.push(i);
  });
  const jaw = bone('jaw'), leftEye = bone('leftEye'), rightEye = bone('rightEye');
  return {
    jaw, leftEye, rightEye, normalized,
    blink: Int16Array.from(blink), mouth: Int16Array.from(mouth), expressions: Int16Array.from(expressions),
    any: jaw >= 0 || leftEye >= 0 || rightEye >= 0 || blink.length + mouth.length + expressions.length > 0,
  };
}
