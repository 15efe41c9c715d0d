#version 330 core
// See default.vert. Without a normal array the face normal comes from screen-space derivatives,
// so an STL or a bare mesh still shows its shape.

in vec3 eyePosition;
in vec3 eyeNormal;
in vec2 uv;
in vec4 vertexColor;

uniform int hes_AttributeMask;  // bit 1: normals, bit 2: texture coordinates of unit 0
uniform int hes_TextureMask;    // bit 0: a texture on unit 0
uniform sampler2D colorMap;     // unit 0 unless the state set says otherwise

out vec4 fragColor;

void main() {
  vec3 n = (hes_AttributeMask & 2) != 0 ? normalize(eyeNormal)
                                        : normalize(cross(dFdx(eyePosition), dFdy(eyePosition)));
  vec3 toEye = normalize(-eyePosition);
  // Two-sided: a headlight lights whatever side faces it.
  float diffuse = abs(dot(n, toEye));
  vec4 base = vertexColor;
  if ((hes_TextureMask & 1) != 0 && (hes_AttributeMask & 4) != 0) base *= texture(colorMap, uv);
  const float ambient = 0.15;
  fragColor = vec4(base.rgb * (ambient + (1.0 - ambient) * diffuse), base.a);
}
