#version 330 core
// The paper's wet-liver BRDF (section 3.4), per pixel: Cook-Torrance with Schlick's Fresnel,
// Beckmann's distribution and Blinn's geometric attenuation, equations (15) to (22), under eight
// point lights, on a normal taken from a tangent-space normal map.
//
// Space: eye space throughout (camera at the origin). The lights are fixed to the model's world
// bound and carried into eye space with hes_ViewMatrix, so turning the model (moving the camera)
// moves the highlights over the wet surface as a real light rig would.
//
// Colour: equation (15) is written for one channel of grey. Here the texture's colour (times the
// vertex colour) scales the ambient and the diffuse fraction k; the specular part is left white,
// as a dielectric's (tissue's) mirror reflection has the light's colour, not the surface's.
//
// Gamma: the colour texture is taken to be sRGB-encoded (as painted or photographed), decoded to
// linear before lighting and the sum encoded back afterwards, since lights add linearly only in
// linear space. The curve is gamma 2.0 (a square, a square root), close to sRGB's ~2.2: on
// llvmpipe the six pow() per pixel of 2.2 cost 8% of the liver's frame. Values above 1 (the
// highlights' cores) clip to white in the framebuffer, after the encoding; nothing before it
// is clamped except n.l and n.v at 0.
//
// The lights: eight at the corners of a cube of half side 2 R around the bound's centre (R the
// bound's radius, so the corners are 2 sqrt(3) R ~ 3.5 R out): far enough that each light's
// direction changes by at most ~17 degrees over the model, so the eight together light every
// side almost evenly (for any normal, the sum of the positive n.l over the corners lies between
// 1.6 and 2.3), near enough to stay point lights whose highlights move with the view. No
// distance falloff: the near and the far side of the model are lit alike. Each has intensity
// 1.2, so the diffuse part k * 1.2 * sum(n.l) ~ 0.25 * 1.2 * 2 = 0.6 plus the ambient 0.08
// shows the texture at about 0.7 of its value (linear; ~0.84 after the encoding); the specular
// peak, (1 - k) * 1.2 * F D / (pi n.v) with F ~ 0.09 and D = 1 / (pi m^2) ~ 354 for m = 0.03,
// is ~9 or more: small, sharp highlights that saturate to white.

in vec3 eyePosition;
in vec3 eyeNormal;
in vec4 eyeTangent;
in vec2 uv;
in vec4 vertexColor;
in vec3 restPosition;  // before the haptic tip's dent (the vertex shader moved eyePosition)

uniform mat4 hes_ViewMatrix;
uniform vec3 hes_SceneCenter;
uniform float hes_SceneRadius;
uniform int hes_AttributeMask;  // bit 1 normals, bit 2 texture coordinates, bit 3 tangents
uniform int hes_TextureMask;    // bit 0 colour map bound, bit 1 normal map bound
// The renderer's comparison toggles; 1 (on) where a program is used without the renderer.
uniform int hes_SpecularEnabled = 1;
uniform int hes_NormalMapEnabled = 1;
// The haptic tip's dent, as in the vertex shader.
uniform vec3 hes_IndentCenter;
uniform vec3 hes_IndentDirection = vec3(0.0, 0.0, -1.0);
uniform float hes_IndentDepth = 0.0;
uniform float hes_IndentTipRadius = 1.0;

uniform sampler2D colorMap;   // unit 0
uniform sampler2D normalMap;  // unit 1: RGB = n * 0.5 + 0.5 in (T = +u, B = +v, N)
// Table 1 of the paper, also the defaults for a state set that does not give them.
uniform float fresnel = 0.09;         // f_lambda, equation (17)
uniform float roughness = 0.03;       // m, equation (18)
uniform float diffuseFraction = 0.25; // k, equation (15)
uniform vec3 ambient = vec3(0.08);    // the ambient term of equation (15)

out vec4 fragColor;

const float kPi = 3.14159265358979;
const float kLightIntensity = 1.2;  // per light, see the header
const float kCubeHalfSide = 2.0;    // in bound radii, see the header

// Toksvig's filtering of the normal map: a mipmapped texel averages the normals under it, and
// the shorter that average, the more they spread. The spread widens the highlight's lobe
// (m^2 + (1 - |n|) / |n|, Beckmann's variance), so that detail too fine for a pixel reads as a
// duller, wider highlight instead of one-pixel glints that flicker as the model turns. An 8-bit
// texel of a unit normal is up to ~0.006 off unit length: that much is taken for no spread.
float normalSpread = 0.0;

// The normal tilted by the dent's slope, per pixel (the mesh's vertices are a few millimetres
// apart, the dent's contact radius about as small): the surface height drops by u(r) along the
// push, so the normal gains du/dr along the radial direction (du/dr = -r / R inside the contact,
// 2 (a sqrt(r^2 - a^2) / r - r asin(a / r)) / (pi R) outside), faded as the displacement is.
vec3 dentedNormal(vec3 n) {
  if (hes_IndentDepth <= 0.0) return n;
  float R = hes_IndentTipRadius, d = hes_IndentDepth;
  float a = sqrt(R * d);
  vec3 q = restPosition - hes_IndentCenter;
  float along = dot(q, hes_IndentDirection);
  vec3 radial = q - along * hes_IndentDirection;
  float r = length(radial);
  if (r < 1e-6 * a) return n;
  float slope = r <= a ? -r / R
                       : 2.0 * (a * sqrt(r * r - a * a) / r - r * asin(a / r)) / (kPi * R);
  float fade = along / (3.0 * a);
  return normalize(n + slope * exp(-fade * fade) * (radial / r));
}

// The shading normal in eye space, facing the viewer's side of the surface.
vec3 shadingNormal() {
  if ((hes_AttributeMask & 2) == 0)  // no normals: the face's own, from screen derivatives
    return normalize(cross(dFdx(eyePosition), dFdy(eyePosition)));
  // Two-sided: a back face seen through an open mesh is shaded as its own front.
  vec3 n = dentedNormal(normalize(gl_FrontFacing ? eyeNormal : -eyeNormal));
  bool mapped = hes_NormalMapEnabled != 0 && (hes_TextureMask & 2) != 0 &&
                (hes_AttributeMask & 12) == 12;
  if (!mapped) return n;
  // Gram-Schmidt: the interpolated tangent is no longer exactly perpendicular to n.
  vec3 t = eyeTangent.xyz - n * dot(n, eyeTangent.xyz);
  if (dot(t, t) < 1e-12) return n;
  t = normalize(t);
  vec3 b = cross(n, t) * (eyeTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = texture(normalMap, uv).rgb * 2.0 - 1.0;
  float len = length(m);
  normalSpread = max(1.0 - len - 0.006, 0.0) / max(len, 0.1);
  return normalize(t * m.x + b * m.y + n * m.z);
}

void main() {
  vec4 base = vertexColor;
  if ((hes_TextureMask & 1) != 0 && (hes_AttributeMask & 4) != 0) base *= texture(colorMap, uv);
  vec3 albedo = base.rgb * base.rgb;  // gamma 2.0 to linear (see the header)

  vec3 n = shadingNormal();
  vec3 v = normalize(-eyePosition);
  float nv = dot(n, v);
  float k = diffuseFraction;
  float m = max(roughness, 1e-3);  // m = 0 would divide by zero in (18)
  float m2 = m * m + normalSpread;  // shadingNormal() set the spread
  float f = fresnel;

  // The cube's corners in eye space: centre + (+-1, +-1, +-1) * half side along the world axes.
  vec3 center = (hes_ViewMatrix * vec4(hes_SceneCenter, 1.0)).xyz;
  float d = kCubeHalfSide * max(hes_SceneRadius, 1e-6);
  vec3 ax = mat3(hes_ViewMatrix)[0] * d;
  vec3 ay = mat3(hes_ViewMatrix)[1] * d;
  vec3 az = mat3(hes_ViewMatrix)[2] * d;

  // Loop invariants, hoisted by hand (llvmpipe runs this per pixel): 1 / m^2, 1 / (pi m^2) of
  // (18) and 1 / (pi n.v) of (16).
  float invM2 = 1.0 / m2;
  float invPiM2 = invM2 / kPi;
  bool specular = hes_SpecularEnabled != 0 && nv > 0.0;
  float invPiNv = specular ? 1.0 / (kPi * nv) : 0.0;

  float diffuseSum = 0.0;
  float specularSum = 0.0;
  for (int i = 0; i < 8; ++i) {
    vec3 corner = center + ((i & 1) != 0 ? ax : -ax) + ((i & 2) != 0 ? ay : -ay) +
                  ((i & 4) != 0 ? az : -az);
    vec3 l = normalize(corner - eyePosition);
    float nl = dot(n, l);
    if (nl <= 0.0) continue;  // the light is behind the surface: no term of (15)
    // (15), the diffuse fraction's n.l (times k and the intensity after the loop).
    diffuseSum += nl;
    // r_s needs n.v > 0: where the mapped normal turns from the eye, (20) goes negative and
    // (16)'s denominator with it, which would give a positive, wrong highlight.
    if (!specular) continue;
    vec3 h = normalize(l + v);  // the half vector (l = -v cannot happen with n.l, n.v > 0)
    float nh = max(dot(n, h), 1e-4);
    float vh = max(dot(v, h), 1e-4);  // = l.h: h bisects l and v
    // (17) Schlick: F = f + (1 - f) (1 - h.v)^5.
    float c = 1.0 - vh;
    float c2 = c * c;
    float F = f + (1.0 - f) * c2 * c2 * c;
    // (18) Beckmann: D = exp(((n.h)^2 - 1) / (m^2 (n.h)^2)) / (pi m^2 (n.h)^4).
    float invNh2 = 1.0 / (nh * nh);
    float D = exp((1.0 - invNh2) * invM2) * invPiM2 * invNh2 * invNh2;
    // (19) to (22) Blinn: G = min(1, 2 (n.h)(n.v) / (v.h), 2 (n.h)(n.l) / (l.h)); with
    // l.h = v.h the two share 2 (n.h) / (v.h).
    float G = min(1.0, 2.0 * nh * min(nv, nl) / vh);
    // (16) r_s = F D G / (pi (n.l)(n.v)), and (15) weighs it with n.l (1 - k): the n.l cancels,
    // so n.l r_s = F D G / (pi n.v).
    specularSum += F * D * G * invPiNv;
  }
  diffuseSum *= kLightIntensity * k;
  specularSum *= kLightIntensity * (1.0 - k);
  // (15): r = ambient + sum over lights; the colour scales ambient and diffuse (see header).
  vec3 linear = albedo * (ambient + vec3(diffuseSum)) + vec3(specularSum);
  fragColor = vec4(sqrt(max(linear, vec3(0.0))), base.a);  // back to gamma 2.0
}
