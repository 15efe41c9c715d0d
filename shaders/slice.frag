#version 330 core
// See slice.vert. No lighting: a slice shows its voxels' colours as painted, from either side.

in vec2 uv;

uniform int hes_TextureMask;  // bit 0: a texture on unit 0
uniform sampler2D colorMap;   // unit 0

out vec4 fragColor;

void main() {
  fragColor = (hes_TextureMask & 1) != 0 ? texture(colorMap, uv) : vec4(1.0, 0.0, 1.0, 1.0);
}
