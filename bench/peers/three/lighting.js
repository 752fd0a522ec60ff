// Part 6's set-up in three.js: six decoded HDR faces (half floats) to a lit, synced frame. A
// benchmark peer (bench/lighting.mjs), written the way three.js's documentation and examples do it:
// - the specular: PMREMGenerator.fromCubemap on a CubeTexture of the faces;
// - the diffuse: LightProbeGenerator.fromCubeRenderTarget, which reads a cube render target back,
//   so the faces are first drawn into one (a CubeCamera over the cube map as the background);
// - a frame of a MeshStandardMaterial sphere (roughness 0.5) with both, then a 1x1 readPixels.
import * as THREE from 'three';
import {LightProbeGenerator} from '/three/examples/jsm/lights/LightProbeGenerator.js';

const size = Number(new URLSearchParams(location.search).get('face') || 256);
const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({canvas, antialias: false});
renderer.setPixelRatio(1);
renderer.setSize(512, 512, false);
renderer.toneMapping = THREE.ACESFilmicToneMapping;
const gl = renderer.getContext(), pixel = new Uint8Array(4);

const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 10);
camera.position.set(0, 0, 3);
camera.lookAt(0, 0, 0);
const scene = new THREE.Scene();
const material = new THREE.MeshStandardMaterial({color: new THREE.Color(0.8, 0.1, 0.1), metalness: 0, roughness: 0.5});
scene.add(new THREE.Mesh(new THREE.SphereGeometry(1, 128, 64), material));
const probe = new THREE.LightProbe();
scene.add(probe);

const pmrem = new THREE.PMREMGenerator(renderer);
pmrem.compileCubemapShader();
const captured = new THREE.WebGLCubeRenderTarget(size, {type: THREE.HalfFloatType});
const cubeCamera = new THREE.CubeCamera(0.1, 10, captured);
const copy = new THREE.Scene();
let prefiltered = null, environment = null;

// faces: six Uint16Array (RGBA half floats, GL's face order). Resolves once the frame is done.
async function setUp(faces) {
  const textures = faces.map((pixels) => new THREE.DataTexture(pixels, size, size, THREE.RGBAFormat, THREE.HalfFloatType));
  const cube = new THREE.CubeTexture(textures);
  Object.assign(cube, {format: THREE.RGBAFormat, type: THREE.HalfFloatType, generateMipmaps: false,
                       minFilter: THREE.LinearFilter, needsUpdate: true});
  const next = pmrem.fromCubemap(cube);
  copy.background = cube;
  cubeCamera.update(renderer, copy);
  const light = await LightProbeGenerator.fromCubeRenderTarget(renderer, captured);
  probe.sh.copy(light.sh);
  if (!material.envMap) material.needsUpdate = true;  // the first time: a program with the map
  material.envMap = next.texture;
  renderer.render(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  prefiltered?.dispose();
  environment?.dispose();
  [prefiltered, environment] = [next, cube];
}

window.bench = {setUp};
document.body.dataset.state = 'ready';
