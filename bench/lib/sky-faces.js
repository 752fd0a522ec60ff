// Six HDR faces of a made-up sunny sky, for bench/lighting.mjs: the same decoded faces for our page
// and for the three.js peer, so that both set up from the same bytes. Half floats, RGBA, in GL's
// face order (+X, -X, +Y, -Y, +Z, -Z) and orientation; `sun` is the sun's azimuth in radians, so
// that two calls give two environments whose set-up cannot reuse the other's.
// A browser module: three.js's DataUtils makes the half floats (served under /three/).
import {toHalfFloat} from '/three/src/extras/DataUtils.js';

// The direction through texel (s, t) of face `face`, with sc, tc in -1..1 (the GL cube map table).
function direction(face, sc, tc) {
  switch (face) {
    case 0: return [1, -tc, -sc];
    case 1: return [-1, -tc, sc];
    case 2: return [sc, 1, tc];
    case 3: return [sc, -1, -tc];
    case 4: return [sc, -tc, 1];
    default: return [-sc, -tc, -1];
  }
}

// Radiance: a blue zenith over a warm horizon, a dark ground, and a sun of 2,000 times the sky's
// radiance, 30 degrees up (the case where part 6's spherical harmonics ring).
function radiance([x, y, z], sun) {
  const length = Math.hypot(x, y, z), dy = y / length;
  const [sx, sy, sz] = [Math.cos(sun) * Math.cos(Math.PI / 6), Math.sin(Math.PI / 6), Math.sin(sun) * Math.cos(Math.PI / 6)];
  const toward = (x * sx + y * sy + z * sz) / length;
  const disc = toward > 0.9996 ? 2000 : 0;  // about 1.6 degrees across
  if (dy < 0) return [0.12 + disc, 0.1 + disc, 0.08 + disc];
  const up = Math.sqrt(dy);
  return [0.9 - 0.7 * up + disc, 0.85 - 0.45 * up + disc, 0.8 + 0.2 * up + disc];
}

export function skyFaces(size, sun) {
  const faces = [];
  for (let face = 0; face < 6; ++face) {
    const pixels = new Uint16Array(size * size * 4);
    for (let t = 0; t < size; ++t) {
      for (let s = 0; s < size; ++s) {
        const rgb = radiance(direction(face, 2 * (s + 0.5) / size - 1, 2 * (t + 0.5) / size - 1), sun);
        const at = 4 * (t * size + s);
        for (let c = 0; c < 3; ++c) pixels[at + c] = toHalfFloat(rgb[c]);
        pixels[at + 3] = toHalfFloat(1);
      }
    }
    faces.push(pixels);
  }
  return faces;
}
