// Issue 24's scene in three.js: near things in the mirror. A benchmark peer (bench/moon.mjs), written
// the way three.js's documentation and examples do a dynamic reflection:
// - the environment: the site's textures/sky (the same six 512x512 JPEG faces as our page's default,
//   laid out for three's convention, see below), a CubeTexture as the scene's background; no
//   mipmaps (our page's default is none either);
// - the mirror: a unit sphere at the origin, MeshBasicMaterial with envMap = a WebGLCubeRenderTarget's
//   texture (three computes that reflection vector per vertex), or with mirror=exact a small
//   ShaderMaterial that reflects per fragment, as our page does;
// - the moon: a sphere of radius 0.4 at (1.6, 0.6, 1.2), a small ShaderMaterial that shows the sky
//   along its world normal (part 1's look);
// - a THREE.CubeCamera at the origin, updated every frame with the mirror hidden, then the frame.
// Every value is shown as stored (no colour-space conversion, no tone mapping), as our page shows an
// 8-bit environment. window.bench.frame() draws one frame and reads one pixel back (the sync).
import * as THREE from 'three';

const params = new URLSearchParams(location.search);
const moonAt = (params.get('moon') ?? '1.6,0.6,1.2,0.4') === 'off' ? null : (params.get('moon') ?? '1.6,0.6,1.2,0.4').split(',').map(Number);
const exact = params.get('mirror') === 'exact';
const mapSize = Number(params.get('dynamic-size') || 256);

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({canvas, antialias: false});
renderer.setPixelRatio(1);
renderer.setSize(512, 512, false);
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;  // values as stored: no conversion on output
const gl = renderer.getContext(), pixel = new Uint8Array(4);

const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
camera.position.set(0, 0, 3);
camera.lookAt(0, 0, 0);
const scene = new THREE.Scene();

// The sky, in three's face order (+x, -x, +y, -y, +z, -z), sampled as stored. three looks a cube
// texture up with x turned over (a skybox seen from inside), our page as GL's table says: so that
// both show the same picture, -x's file goes in +x's place and the other way round, and every face
// is turned over left to right (on a 2D canvas, before the upload; nothing of it is timed).
const FILES = ['negx.jpg', 'posx.jpg', 'posy.jpg', 'negy.jpg', 'posz.jpg', 'negz.jpg'];
const faces = await Promise.all(FILES.map(async (file) => {
  const response = await fetch(`/textures/sky/${file}`);
  const image = await createImageBitmap(await response.blob(), {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
  const face = document.createElement('canvas');
  [face.width, face.height] = [image.width, image.height];
  const context = face.getContext('2d');
  context.setTransform(-1, 0, 0, 1, image.width, 0);
  context.drawImage(image, 0, 0);
  return face;
}));
const sky = new THREE.CubeTexture(faces);
Object.assign(sky, {colorSpace: THREE.NoColorSpace, generateMipmaps: false, minFilter: THREE.LinearFilter, needsUpdate: true});
scene.background = sky;

// Our page's sphere is the slides' tetrahedron subdivided 6 times: 16,384 triangles. 128 x 64
// segments make 16,128.
const geometry = new THREE.SphereGeometry(1, 128, 64);

// A cube map looked up in world space; three turns a CubeTexture's x over (flip -1) and not a render
// target's (flip 1), and so does its background: the moon and the exact mirror follow it.
const worldVertex = `
  varying vec3 vWorld;
  varying vec3 vNormal;
  void main() {
    vec4 world = modelMatrix * vec4(position, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(modelMatrix) * normal;
    gl_Position = projectionMatrix * viewMatrix * world;
  }`;
const lookup = (direction) => new THREE.ShaderMaterial({
  uniforms: {map: {value: null}, flip: {value: 1}},
  vertexShader: worldVertex,
  fragmentShader: `
    uniform samplerCube map;
    uniform float flip;
    varying vec3 vWorld;
    varying vec3 vNormal;
    void main() {
      vec3 d = ${direction};
      gl_FragColor = vec4(textureCube(map, vec3(flip * d.x, d.yz)).rgb, 1.0);
    }`,
});

let cubeCamera = null, target = null;
if (moonAt) {
  target = new THREE.WebGLCubeRenderTarget(mapSize);  // RGBA8, one level, linear: as our page's 8-bit map
  cubeCamera = new THREE.CubeCamera(0.1, 100, target);
  scene.add(cubeCamera);
  const moonMaterial = lookup('normalize(vNormal)');
  Object.assign(moonMaterial.uniforms, {map: {value: sky}, flip: {value: -1}});
  const moon = new THREE.Mesh(geometry, moonMaterial);
  moon.position.set(moonAt[0], moonAt[1], moonAt[2]);
  moon.scale.setScalar(moonAt[3]);
  scene.add(moon);
}
const reflected = moonAt ? target.texture : sky;
let mirrorMaterial;
if (exact) {
  mirrorMaterial = lookup('reflect(vWorld - cameraPosition, normalize(vNormal))');
  Object.assign(mirrorMaterial.uniforms, {map: {value: reflected}, flip: {value: moonAt ? 1 : -1}});
} else {
  mirrorMaterial = new THREE.MeshBasicMaterial({envMap: reflected});  // white x the reflection: a mirror
}
const mirror = new THREE.Mesh(geometry, mirrorMaterial);
scene.add(mirror);

// One frame: the cube camera's six faces (the sky and the moon; three culls the moon from the faces
// it is not in), then the view, then a 1x1 read-back that waits for the GPU.
function frame() {
  if (cubeCamera) {
    mirror.visible = false;
    cubeCamera.update(renderer, scene);
    mirror.visible = true;
  }
  renderer.render(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
}

frame();  // every program compiled, every target made
window.bench = {frame, gl, renderer};
document.body.dataset.state = 'ready';
