// One triangle that covers the whole (tiny) probe target. Every pixel shades the same surface
// point, u_probePoint, so the fragment shader's R and (v·r)^n can be read back and compared
// with the double-precision model.
uniform vec3 u_probePoint;

out vec3 v_posWorld;
out vec3 v_normalWorld;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_posWorld = u_probePoint;
  v_normalWorld = vec3(0.0);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
