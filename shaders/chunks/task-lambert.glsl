// the lab's solution of the lambert task
vec3 shade(vec3 n, vec3 l, vec3 v) {
return u_kd * u_light * lambertTerm(dot(n, l));
}
