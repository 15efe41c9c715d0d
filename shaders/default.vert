#version 330 core
// HES's default program: what a state set without a program is drawn with. Lambert lighting
// from a headlight (as osgviewer's), times the vertex colour, times texture unit 0 when bound.
// Attribute locations and hes_* uniforms: viewer/render/include/render/AttributeLocations.h.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texCoord0;
layout(location = 4) in vec4 color;

uniform mat4 hes_ModelViewMatrix;
uniform mat4 hes_ProjectionMatrix;
uniform mat3 hes_NormalMatrix;

out vec3 eyePosition;
out vec3 eyeNormal;
out vec2 uv;
out vec4 vertexColor;

void main() {
  vec4 eye = hes_ModelViewMatrix * vec4(position, 1.0);
  eyePosition = eye.xyz;
  eyeNormal = hes_NormalMatrix * normal;
  uv = texCoord0;
  vertexColor = color;
  gl_Position = hes_ProjectionMatrix * eye;
}
