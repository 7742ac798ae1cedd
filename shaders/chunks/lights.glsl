// The lecture's lighting model (slide 73, with OpenGL's per-light parts, slides 79–80):
//   I = Σ_i att_i · spot_i · (I_a,i k_a + I_d,i k_d max(0, n·l_i) + I_s,i k_s lobe_i)
// plus the global ambient light times k_a. The slide writes k_s for the ambient term; it is k_a.
// Matches shade() in src/model/lighting.ts. Only the lights and terms the scene uses exist.
#include <lambert>
#if SPECULAR_MODEL == SPECULAR_PHONG
#include <phong>
#elif SPECULAR_MODEL == SPECULAR_BLINN
#include <blinn>
#elif SPECULAR_MODEL != SPECULAR_NONE
#error unknown SPECULAR_MODEL
#endif

#if defined(USE_AMBIENT)
uniform vec3 u_ka;
uniform vec3 u_ambientLight;   // the sum of the scene's ambient lights
#endif
#if USE_DIFFUSE
uniform vec3 u_kd;
#endif
#if SPECULAR_MODEL != SPECULAR_NONE
uniform vec3 u_ks;
#endif

struct LightColour {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

#if NUM_DIR_LIGHTS > 0
uniform vec3 u_dirLightDirView[NUM_DIR_LIGHTS];   // toward the light, unit length
uniform LightColour u_dirLightColour[NUM_DIR_LIGHTS];
#endif
#if NUM_POINT_LIGHTS > 0
uniform vec3 u_pointLightPosView[NUM_POINT_LIGHTS];
uniform LightColour u_pointLightColour[NUM_POINT_LIGHTS];
#if defined(USE_ATTENUATION)
uniform vec3 u_pointLightAtten[NUM_POINT_LIGHTS];  // (k_c, k_l, k_q)
#endif
#endif

// One light's contribution for unit N, V, L, scaled by k (attenuation × spot factor).
vec3 lightTerm(vec3 N, vec3 V, vec3 L, LightColour lc, float k) {
  vec3 c = vec3(0.0);
  float NoL = FP(dot(N, L));
#if defined(USE_AMBIENT)
  c += lc.ambient * u_ka;
#endif
#if USE_DIFFUSE
  c += lc.diffuse * u_kd * lambertTerm(NoL);
#endif
#if SPECULAR_MODEL != SPECULAR_NONE
  // masked by n·l > 0: a light below the horizon must not leak a highlight
  if (NoL > 0.0) c += lc.specular * u_ks * specularTerm(N, V, L);
#endif
  return k * c;
}

#if defined(USE_ATTENUATION)
// 1 / (k_c + k_l r + k_q r²), slide 77. Matches attenuation() in src/model/lights.ts.
float attenuationFactor(vec3 kclq, float r) {
  float d = kclq.x + r * (kclq.y + r * kclq.z);
  return d > 0.0 ? 1.0 / d : 1.0;
}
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
#if defined(USE_AMBIENT)
  c += u_ambientLight * u_ka;
#endif
#if NUM_DIR_LIGHTS > 0
  for (int i = 0; i < NUM_DIR_LIGHTS; i++) {
    c += lightTerm(N, V, u_dirLightDirView[i], u_dirLightColour[i], 1.0);
  }
#endif
#if NUM_POINT_LIGHTS > 0
  for (int i = 0; i < NUM_POINT_LIGHTS; i++) {
    vec3 toLight = u_pointLightPosView[i] - posView;
    float r = length(toLight);
    vec3 L = r > 0.0 ? toLight / r : N;   // the light on the surface itself: treat it as overhead
    float k = 1.0;
#if defined(USE_ATTENUATION)
    k = attenuationFactor(u_pointLightAtten[i], r);
#endif
    c += lightTerm(N, V, L, u_pointLightColour[i], k);
  }
#endif
  return c;
}
