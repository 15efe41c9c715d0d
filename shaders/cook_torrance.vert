#version 330 core
// The paper's wet-liver program (section 3.4, equations 15 to 22), vertex half: it only carries
// eye-space position, normal and tangent frame to the fragment shader, where all the lighting is
// done per pixel (a Beckmann lobe with m = 0.03 is a degree or two wide: interpolated per-vertex
// colours would miss it between the vertices of a 12,000-triangle liver).
// Attribute locations and hes_* uniforms: viewer/render/include/render/AttributeLocations.h.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texCoord0;
layout(location = 3) in vec4 tangent;  // xyz along +u, w: bitangent = cross(N, T) * w is +v
layout(location = 4) in vec4 color;

uniform mat4 hes_ModelViewMatrix;
uniform mat4 hes_ProjectionMatrix;
uniform mat3 hes_NormalMatrix;
// The haptic tip's dent (RenderSettings::indentation, eye space; depth 0: none).
uniform vec3 hes_IndentCenter;
uniform vec3 hes_IndentDirection = vec3(0.0, 0.0, -1.0);
uniform float hes_IndentDepth = 0.0;
uniform float hes_IndentTipRadius = 1.0;

out vec3 eyePosition;
out vec3 eyeNormal;
out vec4 eyeTangent;  // w passed through: the handedness of the (u, v) frame
out vec2 uv;
out vec4 vertexColor;
out vec3 restPosition;  // eye space before the dent: the fragment shader tilts normals from it

const float kPi = 3.14159265358979;

// Hertz's dent of an elastic half-space under a rigid sphere of radius R pressed d deep: the
// surface's displacement at distance r from the axis, inside the contact radius a = sqrt(R d)
// d - r^2 / 2R, outside ((2 a^2 - r^2) asin(a / r) + a sqrt(r^2 - a^2)) / (pi R) (d / 2 at r = a
// either way, falling off as 1 / r). Only the side the tip touches moves: the weight fades over
// three contact radii along the push, so the organ's far side stays where it is.
float dent(vec3 p) {
  if (hes_IndentDepth <= 0.0) return 0.0;
  float R = hes_IndentTipRadius, d = hes_IndentDepth;
  float a = sqrt(R * d);
  vec3 q = p - hes_IndentCenter;
  float along = dot(q, hes_IndentDirection);
  float r = length(q - along * hes_IndentDirection);
  float u = r <= a ? d - r * r / (2.0 * R)
                   : ((2.0 * a * a - r * r) * asin(a / r) + a * sqrt(r * r - a * a)) / (kPi * R);
  float fade = along / (3.0 * a);
  return u * exp(-fade * fade);
}

void main() {
  vec4 eye = hes_ModelViewMatrix * vec4(position, 1.0);
  restPosition = eye.xyz;
  eye.xyz += dent(eye.xyz) * hes_IndentDirection;
  eyePosition = eye.xyz;
  eyeNormal = hes_NormalMatrix * normal;
  // A tangent lies in the surface: it transforms as a direction, not as a normal.
  eyeTangent = vec4(mat3(hes_ModelViewMatrix) * tangent.xyz, tangent.w);
  uv = texCoord0;
  vertexColor = color;
  gl_Position = hes_ProjectionMatrix * eye;
}
