/** Small BVH texts for the BVH reader's tests, with builders for the variants they need. */

/** Options for {@link chainBvh}. */
export interface ChainBvhOptions {
  /** Rotation channel order of the root (after its position channels). Default 'Zrotation Xrotation Yrotation'. */
  rootOrder?: string;
  /** Rotation channel order of the child. Default 'Xrotation Yrotation Zrotation'. */
  childOrder?: string;
  /** Offsets are multiplied by this (1: metres, 100: centimetres). Default 1. */
  unit?: number;
  /** Frames, each 9 values: root x y z, three root angles, three child angles. */
  frames?: number[][];
  /** Override the Frames line's count. */
  declaredFrames?: number;
  frameTime?: string;
}

/** The default frames of {@link chainBvh}: known angles in degrees. */
export const CHAIN_FRAMES: number[][] = [
  [0, 1, 0, 30, 45, 60, 10, 20, 30],
  [0.5, 1, -0.25, -90, 12.5, 170, 0, 90, -45],
];

/**
 * A two-joint chain with an End Site: `Root` (6 channels) -> `Child` (3 channels), 0.5 m
 * apart along +Y, each channel order configurable.
 */
export function chainBvh(options: ChainBvhOptions = {}): string {
  const u = options.unit ?? 1;
  const frames = options.frames ?? CHAIN_FRAMES;
  return [
    'HIERARCHY',
    'ROOT Root',
    '{',
    '  OFFSET 0 0 0',
    `  CHANNELS 6 Xposition Yposition Zposition ${options.rootOrder ?? 'Zrotation Xrotation Yrotation'}`,
    '  JOINT Child',
    '  {',
    `    OFFSET 0 ${0.5 * u} 0`,
    `    CHANNELS 3 ${options.childOrder ?? 'Xrotation Yrotation Zrotation'}`,
    '    End Site',
    '    {',
    `      OFFSET 0 ${0.5 * u} 0`,
    '    }',
    '  }',
    '}',
    'MOTION',
    `Frames: ${options.declaredFrames ?? frames.length}`,
    `Frame Time: ${options.frameTime ?? '0.04'}`,
    ...frames.map((f) => f.map((v, i) => (i < 3 ? v * u : v)).join(' ')),
    '',
  ].join('\n');
}

/**
 * A small humanoid with Daz / Poser names in a given up axis: hip -> abdomen -> chest -> neck
 * -> head, collars and arms, thighs, shins and feet, in centimetres. Its frames walk forward
 * 10 cm a frame while turning 15 degrees about the file's Z, or, with `standHipsCm`, stand
 * still with the hips at that height.
 */
export function humanoidBvh(up: 'y' | 'z' = 'y', nFrames = 3, standHipsCm?: number): string {
  // (x, y, z) in a Y-up frame, written in the file's frame
  const v = (x: number, y: number, z: number): string => (up === 'y' ? `${x} ${y} ${z}` : `${x} ${-z} ${y}`);
  const joint = (name: string, off: string, body: string[]): string[] => [
    `JOINT ${name}`, '{', `OFFSET ${off}`, 'CHANNELS 3 Zrotation Xrotation Yrotation', ...body, '}',
  ];
  const end = (off: string): string[] => ['End Site', '{', `OFFSET ${off}`, '}'];
  const arm = (s: 'l' | 'r', x: number): string[] =>
    joint(`${s}Collar`, v(x * 3, 20, 0), joint(`${s}Shldr`, v(x * 12, 0, 0), joint(`${s}ForeArm`, v(x * 28, 0, 0), joint(`${s}Hand`, v(x * 25, 0, 0), end(v(x * 10, 0, 0))))));
  const leg = (s: 'l' | 'r', x: number): string[] =>
    joint(`${s}Thigh`, v(x * 9, -5, 0), joint(`${s}Shin`, v(0, -42, 0), joint(`${s}Foot`, v(0, -42, 0), end(v(0, -8, 13)))));
  const lines = [
    'HIERARCHY', 'ROOT hip', '{', 'OFFSET 0 0 0', 'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation',
    ...joint('abdomen', v(0, 10, 0), joint('chest', v(0, 24, 0), [
      ...joint('neck', v(0, 17, 0), joint('head', v(0, 10, 0), end(v(0, 20, 0)))),
      ...arm('l', 1), ...arm('r', -1),
    ])),
    ...leg('l', 1), ...leg('r', -1),
    '}',
  ];
  const nChannels = 6 + 3 * (lines.filter((l) => l.startsWith('JOINT')).length);
  lines.push('MOTION', `Frames: ${nFrames}`, 'Frame Time: 0.0333333');
  for (let k = 0; k < nFrames; k++) {
    const values = new Array<number>(nChannels).fill(0);
    const h = standHipsCm ?? 97, z = standHipsCm === undefined ? 10 * k : 0;
    const p = up === 'y' ? [0, h, z] : [0, -z, h];
    values[0] = p[0]; values[1] = p[1]; values[2] = p[2];
    if (standHipsCm === undefined) values[3] = 15 * k; // the root turns about the file's Z
    lines.push(values.join(' '));
  }
  return lines.join('\n') + '\n';
}
