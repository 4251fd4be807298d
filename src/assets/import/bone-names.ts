/**
 * Joint names to humanoid bones: the name table and the tokenizer. A name is split into
 * lower-case tokens (at separators, camelCase humps and digit runs), its side is read from
 * tokens such as `l`, `left`, `R`, `Right` (`.L`, `_r`, `LeftArm`, `lThigh`, `CC_Base_L_Thigh`),
 * rig prefixes are dropped (`mixamorig:`, `mixamorig`, `DEF-`, `ORG-`, `CC_Base_`, `J_Bip_`,
 * `Bip01`), and the remaining tokens, joined, are looked up in {@link BONE_NAME_TABLE}.
 * Covers Mixamo, Blender/Rigify, Unreal, Character Creator, 3ds Max Biped, VRoid,
 * RobotExpressive-style and Daz/Poser (BVH) names, and the canonical VRM names themselves.
 */
import { isHumanoidBoneName, type HumanoidBoneName } from '../../core/skeleton/index.ts';

/** A humanoid bone without its side, as names describe it. Fingers come with a segment. */
export type BoneKind =
  | 'hips' | 'spine' | 'chest' | 'upperChest' | 'neck' | 'head' | 'jaw' | 'eye'
  | 'shoulder' | 'upperArm' | 'lowerArm' | 'hand' | 'upperLeg' | 'lowerLeg' | 'foot' | 'toes'
  | 'thumb' | 'index' | 'middle' | 'ring' | 'little';

/** A table entry: the bone kind and a priority among names of the same kind (higher wins). */
export interface BoneNameEntry {
  readonly kind: BoneKind;
  readonly priority: number;
  /** Torso names: 'anchor' names pin a slot (chest, abdomen); 'ordinal' ones (spine, spine1) fill by position. */
  readonly torso?: 'anchor' | 'ordinal';
}

const e = (kind: BoneKind, priority: number, torso?: 'anchor' | 'ordinal'): BoneNameEntry => (torso ? { kind, priority, torso } : { kind, priority });

/**
 * Joined name tokens (lower case, side, digits and rig prefixes removed) -> bone kind.
 * Exported so that other importers (BVH) map through the same table.
 */
export const BONE_NAME_TABLE: Readonly<Record<string, BoneNameEntry>> = {
  hips: e('hips', 10), hip: e('hips', 8), pelvis: e('hips', 7),
  spine: e('spine', 6, 'ordinal'), abdomen: e('spine', 8, 'anchor'), abdomenlower: e('spine', 8, 'anchor'),
  waist: e('spine', 8, 'anchor'), lowerback: e('spine', 7, 'anchor'), spinelower: e('spine', 7, 'anchor'),
  abdomenupper: e('spine', 5, 'ordinal'), back: e('spine', 4, 'ordinal'),
  chest: e('chest', 9, 'anchor'), torso: e('chest', 8, 'anchor'), thorax: e('chest', 8, 'anchor'), chestlower: e('chest', 8, 'anchor'),
  ribcage: e('chest', 7, 'anchor'), spinemiddle: e('chest', 7, 'anchor'),
  upperchest: e('upperChest', 10, 'anchor'), chestupper: e('upperChest', 9, 'anchor'), spineupper: e('upperChest', 7, 'anchor'),
  neck: e('neck', 10), necklower: e('neck', 9), necktwist: e('neck', 6), neckupper: e('neck', 4),
  head: e('head', 10),
  jaw: e('jaw', 10), mandible: e('jaw', 8),
  eye: e('eye', 10), eyeball: e('eye', 9), faceeye: e('eye', 9),
  shoulder: e('shoulder', 10), clavicle: e('shoulder', 10), collar: e('shoulder', 9), collarbone: e('shoulder', 9),
  upperarm: e('upperArm', 10), uparm: e('upperArm', 9), armupper: e('upperArm', 9), arm: e('upperArm', 8),
  shldr: e('upperArm', 8), shldrbend: e('upperArm', 8), humerus: e('upperArm', 7),
  lowerarm: e('lowerArm', 10), forearm: e('lowerArm', 10), forearmbend: e('lowerArm', 9), lowarm: e('lowerArm', 9),
  loarm: e('lowerArm', 8), armlower: e('lowerArm', 9), elbow: e('lowerArm', 6),
  hand: e('hand', 10), wrist: e('hand', 8), palm: e('hand', 5),
  upperleg: e('upperLeg', 10), upleg: e('upperLeg', 10), thigh: e('upperLeg', 10), thighbend: e('upperLeg', 9),
  legupper: e('upperLeg', 9), femur: e('upperLeg', 7),
  lowerleg: e('lowerLeg', 10), calf: e('lowerLeg', 10), shin: e('lowerLeg', 10), lowleg: e('lowerLeg', 9),
  loleg: e('lowerLeg', 8), leglower: e('lowerLeg', 9), leg: e('lowerLeg', 7), knee: e('lowerLeg', 6),
  foot: e('foot', 10), ankle: e('foot', 8),
  toes: e('toes', 10), toe: e('toes', 10), toebase: e('toes', 10), ball: e('toes', 9),
};

/** Finger words -> finger kind. */
const FINGERS: Readonly<Record<string, BoneKind>> = {
  thumb: 'thumb', index: 'index', middle: 'middle', mid: 'middle', ring: 'ring',
  little: 'little', pinky: 'little', pinkie: 'little', forefinger: 'index',
};

/** Rig prefixes and filler words that say nothing about the bone. */
const NOISE = new Set([
  'mixamorig', 'def', 'org', 'cc', 'base', 'j', 'bip', 'b', 'c', 'sk', 'skeleton', 'armature',
  'character', 'rig', 'jnt', 'joint', 'bone', 'bn', 'adj', 'valvebiped', 'npc', 'bend',
]);

/** Words that mark a helper joint (IK target, twist, end site...): never a humanoid bone. */
const HELPER = new Set([
  'end', 'nub', 'tip', 'top', 'ik', 'target', 'pole', 'twist', 'roll', 'helper', 'corrective',
  'correctiveroot', 'null', 'dummy', 'ctrl', 'control', 'mch', 'socket', 'attach', 'prop',
  'weapon', 'tail', 'ear', 'hair', 'skirt', 'breast', 'bust', 'lid', 'brow', 'tongue', 'teeth',
  'cheek', 'lip', 'nose', 'metacarpal', 'offset', 'pivot', 'goal', 'sec', 'share', 'buttock',
]);

const SIDE_LEFT = new Set(['l', 'left', 'lf', 'lft']);
const SIDE_RIGHT = new Set(['r', 'right', 'rt', 'rgt']);

/** What a joint name says. */
export interface ParsedBoneName {
  readonly kind: BoneKind | null;
  readonly side: 'left' | 'right' | null;
  /** Table priority (0 when kind is null); canonical VRM names get 20. */
  readonly priority: number;
  /** The last number in the name (a segment or spine index), or null. */
  readonly number: number | null;
  /** Torso-name flavour, for spine/chest names. */
  readonly torso: 'anchor' | 'ordinal' | null;
  /** The exact canonical bone when the name is a VRM bone name (`leftUpperArm`). */
  readonly canonical: HumanoidBoneName | null;
}

const CENTRE_KINDS: ReadonlySet<string> = new Set(['hips', 'spine', 'chest', 'upperChest', 'neck', 'head', 'jaw']);

/** A canonical VRM name parsed: its own bone, kind and side. */
function canonicalName(bone: HumanoidBoneName): ParsedBoneName {
  if (CENTRE_KINDS.has(bone)) {
    const torso = bone === 'spine' || bone === 'chest' || bone === 'upperChest' ? 'anchor' : null;
    return { kind: bone as BoneKind, side: null, priority: 20, number: null, torso, canonical: bone };
  }
  const side = bone.startsWith('left') ? 'left' : 'right';
  const rest = bone.slice(side.length);
  const word = rest.charAt(0).toLowerCase() + rest.slice(1);
  const finger = /^(thumb|index|middle|ring|little)/.exec(word);
  const kind = (finger ? finger[1] : word) as BoneKind;
  return { kind, side, priority: 20, number: null, torso: null, canonical: bone };
}

/** Splits a joint name into lower-case tokens. */
export function tokenizeBoneName(name: string): string[] {
  const cut = Math.max(name.lastIndexOf(':'), name.lastIndexOf('|'));
  const bare = cut >= 0 ? name.slice(cut + 1) : name;
  const spaced = bare
    .replace(/([a-z])([A-Z])/g, '$1 $2')
    .replace(/([A-Z]+)([A-Z][a-z])/g, '$1 $2')
    .replace(/([A-Za-z])([0-9])/g, '$1 $2')
    .replace(/([0-9])([A-Za-z])/g, '$1 $2');
  return spaced.split(/[^A-Za-z0-9]+/).filter((s) => s.length > 0).map((s) => s.toLowerCase());
}

/** Strips a side word glued to the front or back of a lower-case token ('leftarm'). */
function gluedSide(token: string): { side: 'left' | 'right'; rest: string } | null {
  for (const [word, side] of [['left', 'left'], ['right', 'right']] as const) {
    if (token.length > word.length && token.startsWith(word)) return { side, rest: token.slice(word.length) };
    if (token.length > word.length && token.endsWith(word)) return { side, rest: token.slice(0, -word.length) };
  }
  return null;
}

/** Reads bone kind, side and number from a joint name. */
export function parseBoneName(name: string): ParsedBoneName {
  const none = { kind: null, side: null, priority: 0, number: null, torso: null, canonical: null } as const;
  const cut = Math.max(name.lastIndexOf(':'), name.lastIndexOf('|'));
  const bare = cut >= 0 ? name.slice(cut + 1) : name;
  if (isHumanoidBoneName(bare)) return canonicalName(bare);
  const tokens = tokenizeBoneName(name);
  let side: 'left' | 'right' | null = null;
  let number: number | null = null;
  let finger: BoneKind | null = null;
  let helper = false;
  const words: string[] = [];
  for (let i = 0; i < tokens.length; i++) {
    let tok = tokens[i];
    if (/^[0-9]+$/.test(tok)) { number = Number(tok); continue; }
    if (SIDE_LEFT.has(tok) || SIDE_RIGHT.has(tok)) {
      // A lone l/r is a side; keep the first one (Bip01 L Thigh, upperarm_l, lThigh).
      if (side === null) side = SIDE_LEFT.has(tok) ? 'left' : 'right';
      continue;
    }
    const glued = gluedSide(tok);
    if (glued && side === null) { side = glued.side; tok = glued.rest; }
    if (NOISE.has(tok)) continue;
    if (HELPER.has(tok)) helper = true;
    if (FINGERS[tok]) finger = FINGERS[tok];
    words.push(tok);
  }
  // The whole key first (CC's NeckTwist01 is its neck), then helper words, then fingers.
  const entry = BONE_NAME_TABLE[words.join('')];
  if (entry) {
    // A sided hip or pelvis (CMU's LHipJoint, Rigify's pelvis.L) is a leg connector, weakly a thigh.
    if (entry.kind === 'hips' && side !== null) return { kind: 'upperLeg', side, priority: 2, number, torso: null, canonical: null };
    return { kind: entry.kind, side, priority: entry.priority, number, torso: entry.torso ?? null, canonical: null };
  }
  if (helper) return { ...none, side, number };
  if (finger) return { kind: finger, side, priority: 10, number, torso: null, canonical: null };
  return { ...none, side, number };
}

/** True for bone kinds that come in left/right pairs. */
export function isPairedKind(kind: BoneKind): boolean {
  return !(kind === 'hips' || kind === 'spine' || kind === 'chest' || kind === 'upperChest' || kind === 'neck' || kind === 'head' || kind === 'jaw');
}

/** The canonical bone for a paired kind and side ('upperArm', 'left' -> 'leftUpperArm'). */
export function sidedBone(kind: BoneKind, side: 'left' | 'right'): HumanoidBoneName {
  const cap = kind.charAt(0).toUpperCase() + kind.slice(1);
  return `${side}${cap}` as HumanoidBoneName;
}
