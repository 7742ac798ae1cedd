// The plane's colour from the interpolated u: red to blue across, with six stripes.
// Straight stripes that meet at the vanishing point are the correct picture; stripes that bend
// where two triangles meet are affine interpolation.
#if defined(USE_NOPERSPECTIVE)
#extension GL_NV_shader_noperspective_interpolation : require
#endif
#define INTERP_PERSPECTIVE 0
#define INTERP_AFFINE 1

#if INTERPOLATION == INTERP_PERSPECTIVE
in float v_u;
#elif defined(USE_NOPERSPECTIVE)
noperspective in float v_u;
#else
in vec2 v_uw;
#endif

out vec4 o_colour;

// Matches planeColour() in src/panels/mach/plane.ts.
vec3 planeColour(float u) {
  return vec3(u, 0.5 + 0.5 * cos(6.283185307179586 * 6.0 * u), 1.0 - u);
}

void main() {
#if INTERPOLATION == INTERP_PERSPECTIVE || defined(USE_NOPERSPECTIVE)
  float u = v_u;
#else
  float u = v_uw.x / v_uw.y;
#endif
  o_colour = vec4(planeColour(u), 1.0);
}
