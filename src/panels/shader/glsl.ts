import { TASKS, TASK_IDS } from './tasks.ts';

/**
 * The shader task's program, as chunks for the assembler (src/shaderlib): a full-screen triangle
 * and a fragment shader that lights an exact sphere (orthographic, as #/lambert's scene: the
 * normal of each pixel is computed, not interpolated) with shade(). shade() comes from
 * chunks/student.glsl (the student's body, wrapped) or, with REFERENCE, from the lab's solution
 * chunks/task-<id>.glsl, which uses the lab's own lambertTerm() and specularLobe().
 * With MODE_PROBE it writes shade() of the probe's inputs unclamped, to a float target.
 */
const VERT = `// a triangle that covers the viewport; no vertex buffers needed
void main() {
  vec2 c = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(c, 0.0, 1.0);
}
`;

const UNIFORMS = `// the uniforms the task texts name
#define TASK_LAMBERT 0
#define TASK_PHONG 1
#define TASK_BLINN 2
#define TASK_ATTENUATION 3
#define TASK_SPOT 4
#define TASK_REFLECT 5
uniform vec3 u_light;        // I_light
uniform vec3 u_kd;           // k_d
uniform vec3 u_ks;           // k_s
#if !defined(REFERENCE)
uniform float u_shininess;   // n_shiny (the reference gets it from <lobe>)
#endif
uniform vec3 u_lightDir;     // directional light: toward the light, unit
uniform vec3 u_lightPos;     // point or spot light, view space
uniform vec3 u_atten;        // (a, b, c) of 1 / (a d² + b d + c)
uniform vec3 u_spotDir;      // the spot's axis, from the light outward
uniform float u_spotCosCutoff;
uniform float u_spotExponent;
vec3 posView;                // the shaded point, view space (set before shade() runs)
`;

const FRAG = `#include <common>
#include <encode>
#include <task-uniforms>
#if defined(REFERENCE)
#include <lambert>
#include <lobe>
${TASK_IDS.map((id, i) => `${i === 0 ? '#if' : '#elif'} TASK == TASK_${id.toUpperCase()}\n#include <task-${id}>`).join('\n')}
#endif
#else
#include <student>
#endif

uniform vec2 u_size;    // drawing-buffer size, pixels
uniform float u_fill;   // the sphere's radius as a fraction of the half-size
#if defined(MODE_PROBE)
uniform vec3 u_probeN;
uniform vec3 u_probeL;
uniform vec3 u_probeP;
#endif
out vec4 o_colour;

void main() {
#if defined(MODE_PROBE)
  posView = u_probeP;
  o_colour = vec4(shade(u_probeN, u_probeL, vec3(0.0, 0.0, 1.0)), 1.0);
#else
  vec2 q = (gl_FragCoord.xy - 0.5 * u_size) / (0.5 * min(u_size.x, u_size.y) * u_fill);
  float r2 = dot(q, q);
  if (r2 >= 1.0) {
    o_colour = vec4(0.08, 0.08, 0.1, 1.0);
    return;
  }
  vec3 n = vec3(q, sqrt(1.0 - r2));   // the unit sphere at the origin: the point is its normal
  posView = n;
#if TASK == TASK_ATTENUATION || TASK == TASK_SPOT
  vec3 l = normalize(u_lightPos - posView);
#else
  vec3 l = u_lightDir;
#endif
  o_colour = vec4(encodeColour(shade(n, l, vec3(0.0, 0.0, 1.0))), 1.0);
#endif
}
`;

/** name → source, for provideChunks-style registration (overrideChunk) */
export const TASK_CHUNKS: Record<string, string> = {
  'programs/shader-task.vert': VERT,
  'programs/shader-task.frag': FRAG,
  'chunks/task-uniforms.glsl': UNIFORMS,
  ...Object.fromEntries(TASK_IDS.map((id) => [`chunks/task-${id}.glsl`, `// the lab's solution of the ${id} task\nvec3 shade(vec3 n, vec3 l, vec3 v) {\n${TASKS[id].solution}\n}\n`])),
};
