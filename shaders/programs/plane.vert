// A plane seen at a grazing angle (slides 93–94). Its colour is a function of u, the
// across-the-plane coordinate, and the question is how u is interpolated between vertices:
//   INTERP_PERSPECTIVE: as the GPU does by default, correct on the plane;
//   INTERP_AFFINE:      linearly in screen space, as if the plane were parallel to the screen.
// Affine uses the noperspective qualifier where the browser has it; otherwise it interpolates
// (u·w, w) perspective-correctly and divides, which cancels the perspective weighting.
#if defined(USE_NOPERSPECTIVE)
#extension GL_NV_shader_noperspective_interpolation : require
#endif
#define INTERP_PERSPECTIVE 0
#define INTERP_AFFINE 1

in vec3 a_position;
layout(location = 1) in vec2 a_uv;

uniform mat4 u_modelView;
uniform mat4 u_projection;

#if INTERPOLATION == INTERP_PERSPECTIVE
out float v_u;
#elif defined(USE_NOPERSPECTIVE)
noperspective out float v_u;
#else
out vec2 v_uw;   // (u·w, w)
#endif

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
#if INTERPOLATION == INTERP_PERSPECTIVE || defined(USE_NOPERSPECTIVE)
  v_u = a_uv.x;
#else
  v_uw = vec2(a_uv.x, 1.0) * gl_Position.w;
#endif
}
