// The WebGL2 renderer's shaders and the layout they share with it: data textures of
// rowTexels items per row, and the palette slots of uPalette.
import { resultClasses } from '../model/colours';
import { unknownColour } from '../model/liveEdges';

/** Texels per row of every data texture. */
export const rowTexels = 2048;
export const rowShift = 11;

// Palette slots in the shaders' uPalette: result colours first (closed, then open), then
// the fixed layers. A result colour class (polylineColours) indexes straight into it.
export const resultSlots = 2 * resultClasses;
export const slot = {
  delaunay: 12,
  graph: 13,
  truth: 14,
  point: 15,
  selected: 16,
  openEnd: 17,
  unknown: 18,
  errorCorrect: 19,
  errorMissing: 20,
  errorExtra: 21,
  outlier: 22,
} as const;
export const paletteSize = 23;

const common = /* glsl */ `#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D uPos;
uniform vec4 uCentre;   // view centre: high x, high y, low x, low y
uniform float uScale;   // device pixels per world unit
uniform vec2 uHalfSize; // half the canvas in device pixels
ivec2 texel(int i) { return ivec2(i & ${rowTexels - 1}, i >> ${rowShift}); }
vec2 devicePosition(uint i) {
  vec4 t = texelFetch(uPos, texel(int(i)), 0);
  return ((t.xy - uCentre.xy) + (t.zw - uCentre.zw)) * uScale;
}
// Two triangles per quad: vertex k of 6 -> corner 0..3 (bit 0: x side, bit 1: y side).
int corner(int k) { return k < 3 ? k : k == 3 ? 2 : k == 4 ? 1 : 3; }`;

export const edgeVertex = /* glsl */ `${common}
uniform highp usampler2D uEdges; // a, b, colour class
uniform float uHalfWidth;
uniform vec4 uPalette[${paletteSize}];
uniform int uFixed; // a palette slot, or -1 for each edge's colour class
out vec2 vLocal;
out float vLength;
flat out vec4 vColour;
void main() {
  int e = gl_VertexID / 6;
  int c = corner(gl_VertexID - 6 * e);
  uvec4 t = texelFetch(uEdges, texel(e), 0);
  if (t.x == t.y) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  vec2 a = devicePosition(t.x);
  vec2 b = devicePosition(t.y);
  vec2 d = b - a;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  float r = uHalfWidth + 1.0;
  float along = (c & 1) == 0 ? -r : len + r;
  float side = (c & 2) == 0 ? -r : r;
  vLocal = vec2(along, side);
  vLength = len;
  int k = uFixed >= 0 ? uFixed : (t.z == ${unknownColour}u ? ${slot.unknown} : int(t.z));
  vColour = uPalette[k];
  gl_Position = vec4((a + dir * along + nrm * side) / uHalfSize, 0.0, 1.0);
}`;

export const edgeFragment = /* glsl */ `#version 300 es
precision highp float;
uniform float uHalfWidth;
uniform float uDash; // dash period in device pixels, 0 for a solid line
in vec2 vLocal;
in float vLength;
flat in vec4 vColour;
out vec4 outColour;
void main() {
  float x = clamp(vLocal.x, 0.0, vLength);
  float dist = length(vec2(vLocal.x - x, vLocal.y));
  float alpha = clamp(uHalfWidth + 0.5 - dist, 0.0, 1.0);
  if (uDash > 0.0 && mod(vLocal.x, uDash) > 0.5 * uDash) alpha = 0.0;
  if (alpha <= 0.0) discard;
  outColour = vec4(vColour.rgb, 1.0) * (vColour.a * alpha);
}`;

export const pointVertex = /* glsl */ `${common}
uniform highp usampler2D uList; // point indices, when uMode is 1
uniform float uRadius;
uniform int uMode; // 0: point k, 1: the k-th listed point, 2: a 2x2 sprite for point k
out vec2 vLocal;
void main() {
  if (uMode == 2) {
    gl_PointSize = 2.0;
    vLocal = vec2(0.0);
    gl_Position = vec4(devicePosition(uint(gl_VertexID)) / uHalfSize, 0.0, 1.0);
    return;
  }
  int k = gl_VertexID / 6;
  int c = corner(gl_VertexID - 6 * k);
  uint i = uMode == 1 ? texelFetch(uList, texel(k), 0).x : uint(k);
  float r = uRadius + 1.0;
  vLocal = vec2((c & 1) == 0 ? -r : r, (c & 2) == 0 ? -r : r);
  gl_Position = vec4((devicePosition(i) + vLocal) / uHalfSize, 0.0, 1.0);
}`;

export const pointFragment = /* glsl */ `#version 300 es
precision highp float;
uniform float uRadius;
uniform float uRing; // half the ring's thickness, or 0 for a disc
uniform vec4 uColour;
in vec2 vLocal;
out vec4 outColour;
void main() {
  float d = length(vLocal);
  float alpha = uRing > 0.0 ? clamp(uRing + 0.5 - abs(d - uRadius), 0.0, 1.0)
                            : clamp(uRadius + 0.5 - d, 0.0, 1.0);
  if (alpha <= 0.0) discard;
  outColour = vec4(uColour.rgb, 1.0) * (uColour.a * alpha);
}`;
