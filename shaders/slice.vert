#version 330 core
// The seed-picking view's slices (viewer/seeds): a textured quad, unlit, its colours painted on
// the CPU (window/level, the threshold tint, the seeds) into texture unit 0.
// Attribute locations and hes_* uniforms: viewer/render/include/render/AttributeLocations.h.

layout(location = 0) in vec3 position;
layout(location = 2) in vec2 texCoord0;

uniform mat4 hes_ModelViewMatrix;
uniform mat4 hes_ProjectionMatrix;

out vec2 uv;

void main() {
  uv = texCoord0;
  gl_Position = hes_ProjectionMatrix * (hes_ModelViewMatrix * vec4(position, 1.0));
}
