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

out vec3 eyePosition;
out vec3 eyeNormal;
out vec4 eyeTangent;  // w passed through: the handedness of the (u, v) frame
out vec2 uv;
out vec4 vertexColor;

void main() {
  vec4 eye = hes_ModelViewMatrix * vec4(position, 1.0);
  eyePosition = eye.xyz;
  eyeNormal = hes_NormalMatrix * normal;
  // A tangent lies in the surface: it transforms as a direction, not as a normal.
  eyeTangent = vec4(mat3(hes_ModelViewMatrix) * tangent.xyz, tangent.w);
  uv = texCoord0;
  vertexColor = color;
  gl_Position = hes_ProjectionMatrix * eye;
}
