/**
 * The shapes import hands back: the result, its report, the humanoid mapping and the options.
 * Plain data only, so a result can cross a worker boundary or be printed as JSON.
 */
import type { ClipDef } from '../../core/clip/index.ts';
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import type { HumanoidBoneName, SkeletonDef } from '../../core/skeleton/index.ts';

/** How a bone was mapped: from the file's own declaration (VRM), a joint name, or the shape. */
export type MappingMethod = 'declared' | 'name' | 'topology';

/**
 * A skeleton's joints mapped onto the canonical (VRM 1.0) humanoid bones.
 * `bones` holds joint names; `method` says how each bone was found.
 */
export interface HumanoidMapping {
  readonly bones: Partial<Record<HumanoidBoneName, string>>;
  readonly method: Partial<Record<HumanoidBoneName, MappingMethod>>;
  /** Joints that are no humanoid bone, in skeleton order. */
  readonly unmapped: readonly string[];
  /** Core bones (see {@link CORE_BONES}) that could not be mapped. */
  readonly missing: readonly HumanoidBoneName[];
  /** 0..1: how much of the core set mapped, and how surely (declared and names count more). */
  readonly confidence: number;
  /** False where the shape is no humanoid's (a quadruped): then `bones` is empty. */
  readonly isHumanoid: boolean;
  /** Humanoid capabilities the skeleton lacks ('no head', 'no fingers', 'not a humanoid'). */
  readonly lacks: readonly string[];
  /** Rejected name matches and other findings, as diagnostics. */
  readonly diagnostics: readonly Diagnostic[];
}

/** The core humanoid bones every mapping reports on (`missing` lists those it lacks). */
export const CORE_BONES: readonly HumanoidBoneName[] = [
  'hips', 'spine', 'chest', 'neck', 'head',
  'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightUpperArm', 'rightLowerArm', 'rightHand',
  'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot',
];

/** An axis name: where "up" (or "forward") pointed before normalization. */
export type AxisName = '+X' | '-X' | '+Y' | '-Y' | '+Z' | '-Z' | 'oblique';

/** What the importer found and did, for the user and for `npm run inspect`. */
export interface ImportReport {
  /** 'glb', 'gltf', 'vrm0', 'vrm1', 'vrma' (or 'bvh', 'fbx', where another importer fills the report). */
  readonly format: 'glb' | 'gltf' | 'vrm0' | 'vrm1' | 'vrma' | 'bvh' | 'fbx';
  /** Standing height after import, metres (lowest foot to the head top). */
  readonly heightM: number;
  /** The height measured in the file, in file units after node scales. */
  readonly originalHeight: number;
  /** True when the height was changed (implausible, or `heightM` given). */
  readonly rescaled: boolean;
  /** The factor applied to every length (1 when kept). */
  readonly scale: number;
  /**
   * The world-space correction applied to the file's scene frame: p' = scale * rotate(rotation,
   * p) + offset (rotation x y z w). Apply it to the file's meshes to show them with the skeleton.
   */
  readonly correction: {
    readonly rotation: readonly [number, number, number, number];
    readonly scale: number;
    readonly offset: readonly [number, number, number];
  };
  /** A guess at the file's length unit from its height ('m', 'cm', ...; 'unknown'). */
  readonly units: 'm' | 'dm' | 'cm' | 'mm' | 'unknown';
  /** The axis that pointed up in the file's scene frame (glTF says +Y). */
  readonly upAxis: AxisName;
  /**
   * The up axis in the skeleton's own frame (its root joint's parent node), before the file's
   * node transforms: a Z-up export wrapped in a converting node (CesiumMan) says '+Z' here.
   */
  readonly sourceUpAxis: AxisName;
  /** The axis the character faced in the file's scene frame (glTF says +Z). */
  readonly forwardAxis: AxisName;
  /** How the facing was found: from the toes, from named left/right limbs, or assumed. */
  readonly facingFrom: 'toes' | 'sides' | 'default';
  /** The rest pose's arms: angle below horizontal, degrees (NaN without arms). */
  readonly armAngleDeg: number;
  /** 'T-pose' (arms within 20 degrees of horizontal), 'A-pose' (20..70), 'arms-down', 'unknown'. */
  readonly restPose: 'T-pose' | 'A-pose' | 'arms-down' | 'unknown';
  /** Humanoid capabilities it lacks, as in {@link HumanoidMapping.lacks}. */
  readonly lacks: readonly string[];
  /** Number of joints. */
  readonly nJoints: number;
}

/** A successful import: skeleton (with `humanoid` filled in), clips, mapping and report. */
export interface ImportSuccess {
  readonly ok: true;
  readonly skeleton: SkeletonDef;
  readonly clips: ClipDef[];
  readonly mapping: HumanoidMapping;
  readonly report: ImportReport;
  readonly diagnostics: Diagnostic[];
}

/** A failed import: only diagnostics, nothing half-imported. */
export interface ImportFailure {
  readonly ok: false;
  readonly diagnostics: Diagnostic[];
}

/** The result of {@link importGltf} and {@link importVrma}. */
export type ImportResult = ImportSuccess | ImportFailure;

/** Options for import. Every field is optional; see {@link DEFAULT_IMPORT_OPTIONS}. */
export interface ImportOptions {
  /** The file's name, for messages and for naming a clip the file leaves unnamed. */
  fileName?: string;
  /** Refuse files larger than this many bytes. Default 64 MiB. */
  maxBytes?: number;
  /** Standing height in metres to scale to, whatever the file says. */
  heightM?: number;
  /** Resampling rate in Hz; default: the source's own rate when its keys are uniform, else 30. */
  fps?: number;
  /** Longest clip accepted, seconds; longer ones are skipped with a diagnostic. Default 3600. */
  maxClipS?: number;
}

/** The defaults behind {@link ImportOptions}. */
export const DEFAULT_IMPORT_OPTIONS = {
  maxBytes: 64 * 1024 * 1024,
  /** The fallback resampling rate, Hz. */
  fps: 30,
  maxClipS: 3600,
  /** Heights in this range (metres) are kept; others are rescaled to `defaultHeightM`. */
  plausibleHeightM: [1.5, 2.0] as const,
  defaultHeightM: 1.75,
} as const;
