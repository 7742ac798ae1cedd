// The lecture's lighting model (slide 73, with OpenGL's per-light parts, slides 79–80):
//   I = emission + Σ_i att_i · spot_i · (I_a,i k_a + I_d,i k_d max(0, n·l_i) + I_s,i k_s lobe_i)
// plus the global ambient light times k_a. The slide writes k_s for the ambient term; it is k_a.
// Matches shade() in src/model/lighting.ts. Only the lights and terms the scene uses exist.

// Which terms the view shows: the total, or one of them alone. A scene that shows one term
// usually leaves the others' USE_ defines out as well (surfaceDefines does), so they are not
// compiled; the checks below keep the selection right even when it does not.
// Keep in step with TERMS_VARIANT in src/shaderlib/features.ts.
#define TERMS_ALL 0
#define TERMS_AMBIENT 1
#define TERMS_DIFFUSE 2
#define TERMS_SPECULAR 3
#if !defined(TERMS_MODEL)
#define TERMS_MODEL TERMS_ALL
#endif
#if TERMS_MODEL != TERMS_ALL && TERMS_MODEL != TERMS_AMBIENT && TERMS_MODEL != TERMS_DIFFUSE && TERMS_MODEL != TERMS_SPECULAR
#error unknown TERMS_MODEL
#endif

#include <lambert>
#if SPECULAR_MODEL == SPECULAR_PHONG
#include <phong>
#elif SPECULAR_MODEL == SPECULAR_BLINN
#include <blinn>
#elif SPECULAR_MODEL != SPECULAR_NONE
#error unknown SPECULAR_MODEL
#endif

// Light × material, channel by channel, multiplied once per draw on the CPU (lightProduct() in
// src/gl/light-products.ts, to the same float bits the GPU would get), as OpenGL's fixed-function
// pipeline does: per pixel each term is then one vector multiply-add. On a GPU that runs the
// shader in software (SwiftShader) every vector operation costs: 0.83 → 0.72 of three.js's
// frame (npm run bench). Only the terms the scene uses have a member.
struct LightProduct {
#if defined(USE_AMBIENT)
  vec3 ambient;    // I_a,i ⊙ k_a
#endif
#if USE_DIFFUSE
  vec3 diffuse;    // I_d,i ⊙ k_d
#endif
#if SPECULAR_MODEL != SPECULAR_NONE
  vec3 specular;   // I_s,i ⊙ k_s
#endif
#if !defined(USE_AMBIENT) && !USE_DIFFUSE && SPECULAR_MODEL == SPECULAR_NONE
  float none;      // a struct needs a member (a scene of emission alone)
#endif
};

#if defined(USE_AMBIENT)
uniform vec3 u_ambientProduct;  // the sum of the scene's ambient lights ⊙ k_a
#endif
#if defined(USE_EMISSION)
uniform vec3 u_emission;        // light the surface gives off itself: no light needed
#endif

#if NUM_DIR_LIGHTS > 0
uniform vec3 u_dirLightDirView[NUM_DIR_LIGHTS];   // toward the light, unit length
uniform LightProduct u_dirLightProduct[NUM_DIR_LIGHTS];
#endif
#if NUM_POINT_LIGHTS > 0
uniform vec3 u_pointLightPosView[NUM_POINT_LIGHTS];
uniform LightProduct u_pointLightProduct[NUM_POINT_LIGHTS];
#if defined(USE_ATTENUATION)
uniform vec3 u_pointLightAtten[NUM_POINT_LIGHTS];  // (k_c, k_l, k_q)
#endif
#endif
#if NUM_SPOT_LIGHTS > 0
uniform vec3 u_spotLightPosView[NUM_SPOT_LIGHTS];
uniform vec3 u_spotLightDirView[NUM_SPOT_LIGHTS];   // the spot's axis, from the light outward, unit
uniform float u_spotLightCosCutoff[NUM_SPOT_LIGHTS]; // cos(cutoff), computed on the CPU; −2: no cone
uniform float u_spotLightExponent[NUM_SPOT_LIGHTS];
uniform LightProduct u_spotLightProduct[NUM_SPOT_LIGHTS];
#if defined(USE_ATTENUATION)
uniform vec3 u_spotLightAtten[NUM_SPOT_LIGHTS];   // (k_c, k_l, k_q)
#endif
#endif

// One light's contribution for unit N, V, L; the caller scales a point or spot light's by its
// attenuation and spot factor (a directional light's needs no multiplication by 1).
vec3 lightTerm(vec3 N, vec3 V, vec3 L, LightProduct lp) {
  vec3 c = vec3(0.0);
  float NoL = FP(dot(N, L));
#if defined(USE_AMBIENT) && (TERMS_MODEL == TERMS_ALL || TERMS_MODEL == TERMS_AMBIENT)
  c += lp.ambient;
#endif
#if USE_DIFFUSE && (TERMS_MODEL == TERMS_ALL || TERMS_MODEL == TERMS_DIFFUSE)
  c += lp.diffuse * lambertTerm(NoL);
#endif
#if SPECULAR_MODEL != SPECULAR_NONE && (TERMS_MODEL == TERMS_ALL || TERMS_MODEL == TERMS_SPECULAR)
  // masked by n·l > 0: a light below the horizon must not leak a highlight
  if (NoL > 0.0) c += lp.specular * specularTerm(N, V, L);
#endif
  return c;
}

#if defined(USE_ATTENUATION)
// 1 / (k_c + k_l r + k_q r²), slide 77. Matches attenuation() in src/model/lights.ts.
float attenuationFactor(vec3 kclq, float r) {
  float d = kclq.x + r * (kclq.y + r * kclq.z);
  return d > 0.0 ? 1.0 / d : 1.0;
}
#endif

#if NUM_SPOT_LIGHTS > 0
// The spot's cone (slide 41, GL_SPOT_CUTOFF / GL_SPOT_EXPONENT): (cos α)^e inside, 0 outside,
// α the angle between the axis and the direction from the light to the point.
// Matches spotFactor() in src/model/lights.ts.
float spotFactor(float cosAlpha, float cosCutoff, float e) {
  if (cosCutoff <= -1.0) return 1.0;      // cutoff 180°: no cone, and OpenGL ignores the exponent
  if (cosAlpha < cosCutoff) return 0.0;   // outside the cone: no light at all
  if (e == 0.0) return 1.0;               // exponent 0: uniform inside the cone
  if (cosAlpha <= 0.0) return 0.0;
  return exp2(e * log2(cosAlpha));
}
#endif

#if defined(USE_SATURATION)
// Saturation view: the framebuffer clamps every channel to 1. Where the sum goes beyond that,
// show how far (magenta just above 1, yellow at 2 and more); elsewhere a grey level.
// Matches saturationColour() in src/model/lighting.ts.
vec3 saturationColour(vec3 c) {
  float over = max(c.r, max(c.g, c.b));
  if (over > 1.0) return mix(vec3(1.0, 0.0, 1.0), vec3(1.0, 1.0, 0.0), min(over - 1.0, 1.0));
  return vec3((c.r + c.g + c.b) / 3.0);
}
#endif

#if NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0
// Direction to a light at lightPos and its distance. A light exactly on the shaded point has
// no direction: L = 0, so n·l = 0 and it adds no diffuse or specular light (its ambient part
// stays), as normalize() in src/model/vec.ts and shade() in src/model/lighting.ts say.
vec3 toLightDir(vec3 lightPos, vec3 posView, out float r) {
  vec3 toLight = lightPos - posView;
  r = length(toLight);
  return r > 0.0 ? toLight / r : vec3(0.0);
}
#endif

// One macro per light kind, expanded once per light with a constant index.
#if NUM_DIR_LIGHTS > 0
#define DIR_LIGHT(i) c += lightTerm(N, V, u_dirLightDirView[i], u_dirLightProduct[i]);
#endif
// POINT_ATTEN / SPOT_ATTEN: the attenuation factor with its multiplication, or nothing at all
// when the scene has no attenuation (a multiplication by 1 still costs a vector operation).
#if NUM_POINT_LIGHTS > 0
#if defined(USE_ATTENUATION)
#define POINT_ATTEN(i) attenuationFactor(u_pointLightAtten[i], r) *
#else
#define POINT_ATTEN(i)
#endif
#define POINT_LIGHT(i) { float r; vec3 L = toLightDir(u_pointLightPosView[i], posView, r); c += POINT_ATTEN(i) lightTerm(N, V, L, u_pointLightProduct[i]); }
#endif
#if NUM_SPOT_LIGHTS > 0
#if defined(USE_ATTENUATION)
#define SPOT_ATTEN(i) * attenuationFactor(u_spotLightAtten[i], r)
#else
#define SPOT_ATTEN(i)
#endif
#define SPOT_LIGHT(i) { float r; vec3 L = toLightDir(u_spotLightPosView[i], posView, r); float k = spotFactor(dot(-L, u_spotLightDirView[i]), u_spotLightCosCutoff[i], u_spotLightExponent[i]); c += (k SPOT_ATTEN(i)) * lightTerm(N, V, L, u_spotLightProduct[i]); }
#endif

// N: unit normal in view space; posView: the shaded point in view space.
vec3 shadeSurface(vec3 N, vec3 posView) {
#if SPECULAR_MODEL != SPECULAR_NONE
#if defined(USE_ORTHOGRAPHIC)
  vec3 V = vec3(0.0, 0.0, 1.0);   // every ray of an orthographic camera is parallel to −z
#else
  vec3 V = normalize(-posView);
#endif
#else
  vec3 V = vec3(0.0);
#endif
  vec3 c = vec3(0.0);
#if defined(USE_AMBIENT) && (TERMS_MODEL == TERMS_ALL || TERMS_MODEL == TERMS_AMBIENT)
  c += u_ambientProduct;
#endif
  // The lights are unrolled: EACH_LIGHT is one DIR_LIGHT(i), POINT_LIGHT(i) or SPOT_LIGHT(i) per
  // light the scene has, written by surfaceDefines() (src/shaderlib/features.ts). SwiftShader
  // runs a loop over a uniform array as a real loop, about 3× slower per pixel (bench: 104 vs
  // 33 ms a frame at 1920×1080).
#if defined(EACH_LIGHT)
  EACH_LIGHT
#endif
#if defined(USE_EMISSION) && TERMS_MODEL == TERMS_ALL
  c += u_emission;   // emission belongs to no term: it shows only in the total
#endif
#if defined(USE_SATURATION)
  c = saturationColour(c);
#endif
  return c;
}
