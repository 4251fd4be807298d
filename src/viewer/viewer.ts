/**
 * The viewer: a WebGL2 renderer on a given canvas, a scene with ground and lights, and a
 * fixed camera framing a standing character at the origin.
 */
import * as THREE from 'three';

/** Options for {@link createViewer}. */
export interface ViewerOptions {
  /** Drawing-buffer width in CSS pixels (pixel ratio is fixed at 1 for reproducible images). */
  width: number;
  /** Drawing-buffer height in CSS pixels. */
  height: number;
  /** Background colour (sRGB hex). Default 0xdfe6ee. */
  background?: number;
  /** Whether to render shadows from the key light. Default true. */
  shadows?: boolean;
}

/** A viewer; created by {@link createViewer}. */
export interface Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** Draws one frame. Allocates: no. */
  render(): void;
  /**
   * Moves the camera so it frames a character standing at (x, 0, z) from the default angle
   * (world metres). Allocates: no.
   */
  frame(x: number, z: number): void;
  /** Frees the renderer and everything the viewer itself created (not objects added later). */
  dispose(): void;
}

/** Where the camera looks: about the chest of a 1.75 m figure standing at the origin (metres). */
const LOOK_AT = new THREE.Vector3(0, 0.88, 0);
const CAMERA_POSITION = new THREE.Vector3(1.7, 1.45, 3.7);
const _target = new THREE.Vector3();

/**
 * Creates a viewer drawing into `canvas`. Marks the canvas `data-webgl="2"` once the
 * renderer's context is confirmed to be WebGL2 (the e2e tests read it). Throws when WebGL2
 * is unavailable (three.js needs it).
 */
export function createViewer(canvas: HTMLCanvasElement, options: ViewerOptions): Viewer {
  const { width, height } = options;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true, powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, true);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  const useShadows = options.shadows ?? true;
  renderer.shadowMap.enabled = useShadows;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  const gl = renderer.getContext();
  if (typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext) {
    canvas.dataset.webgl = '2';
  }

  const scene = new THREE.Scene();
  const background = options.background ?? 0xdfe6ee;
  scene.background = new THREE.Color(background);

  const camera = new THREE.PerspectiveCamera(38, width / height, 0.1, 100);
  camera.position.copy(CAMERA_POSITION);
  camera.lookAt(LOOK_AT);

  const hemi = new THREE.HemisphereLight(0xf4f7ff, 0x7a6f60, 1.6);
  scene.add(hemi);
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(2.5, 5, 3);
  sun.castShadow = useShadows;
  sun.shadow.mapSize.set(1024, 1024);
  sun.shadow.camera.left = -3; sun.shadow.camera.right = 3;
  sun.shadow.camera.top = 3; sun.shadow.camera.bottom = -3;
  sun.shadow.camera.near = 0.5; sun.shadow.camera.far = 15;
  sun.shadow.bias = -0.0005;
  scene.add(sun);

  // Fade the ground into the sky, so aliased grid lines at grazing angles disappear.
  scene.fog = new THREE.Fog(background, 7, 16);
  const groundGeometry = new THREE.PlaneGeometry(40, 40);
  const groundMaterial = new THREE.MeshStandardMaterial({ color: 0xc9ced4, roughness: 1, metalness: 0 });
  const ground = new THREE.Mesh(groundGeometry, groundMaterial);
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = useShadows;
  ground.name = 'ground';
  scene.add(ground);
  const grid = new THREE.GridHelper(24, 24, 0x9aa2ab, 0xaeb5bd);
  // Just above the plane so it never z-fights with it.
  grid.position.y = 0.001;
  scene.add(grid);

  return {
    renderer, scene, camera,
    render(): void {
      renderer.render(scene, camera);
    },
    frame(x: number, z: number): void {
      _target.set(x, 0, z).add(LOOK_AT);
      camera.position.set(x, 0, z).add(CAMERA_POSITION);
      camera.lookAt(_target);
    },
    dispose(): void {
      scene.remove(hemi, sun, ground, grid);
      sun.dispose();
      hemi.dispose();
      groundGeometry.dispose();
      groundMaterial.dispose();
      grid.geometry.dispose();
      (grid.material as THREE.Material).dispose();
      renderer.dispose();
      canvas.removeAttribute('data-webgl');
    },
  };
}
