// the lab's solution of the attenuation task
vec3 shade(vec3 n, vec3 l, vec3 v) {
float d = length(u_lightPos - posView);
float att = 1.0 / (u_atten.x * d * d + u_atten.y * d + u_atten.z);
return att * u_kd * u_light * lambertTerm(dot(n, l));
}
