// W07P3 in three.js: a mirror sphere in a cube-mapped world. A benchmark peer (bench/run.mjs).
import {
  CubeTextureLoader, Mesh, MeshBasicMaterial, PerspectiveCamera, Scene, SphereGeometry, SRGBColorSpace, WebGLRenderer,
} from 'three';

const params = new URLSearchParams(location.search);
const folder = params.get('cubemap') || '/textures/sky';
const ext = params.get('ext') || 'jpg';

const canvas = document.getElementById('view');
const renderer = new WebGLRenderer({canvas, antialias: false});
renderer.setPixelRatio(1);
renderer.setSize(512, 512, false);

const camera = new PerspectiveCamera(45, 1, 0.1, 10);
camera.position.set(0, 0, 3);
camera.lookAt(0, 0, 0);

const scene = new Scene();
let loaded = false;
let dirty = true;
const envMap = new CubeTextureLoader()
  .setPath(`${folder}/`)
  .load(['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map((n) => `${n}.${ext}`), () => {
    loaded = true;
    dirty = true;
    performance.mark('peer-textures');
  });
envMap.colorSpace = SRGBColorSpace;
scene.background = envMap;

// About the triangle count of our sphere at level L (4 * 4^L): 2^(L+1) x 2^L segments.
const sphereGeometry = (level) => new SphereGeometry(1, 2 ** (level + 1), 2 ** level);
const sphere = new Mesh(sphereGeometry(Number(params.get('subdivisions') || 6)), new MeshBasicMaterial({envMap}));
scene.add(sphere);

const draw = () => renderer.render(scene, camera);
let drawn = false;
renderer.setAnimationLoop(() => {
  if (!dirty) return;
  draw();
  dirty = false;
  if (loaded && !drawn) {
    drawn = true;
    performance.mark('peer-first-frame');
    document.body.dataset.state = 'ready';
  }
});

// For bench/run.mjs: draw on demand.
window.bench = {
  gl: renderer.getContext(),
  setPart: () => {},
  setSubdivisions: (level) => {
    sphere.geometry.dispose();
    sphere.geometry = sphereGeometry(level);
  },
  draw,
};
