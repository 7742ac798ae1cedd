// the lab's solution of the reflect task
vec3 shade(vec3 n, vec3 l, vec3 v) {
float NoL = dot(n, l);
vec3 r = 2.0 * n * NoL - l;
float spec = NoL > 0.0 ? specularLobe(dot(r, v), u_shininess) : 0.0;
return u_light * (u_kd * lambertTerm(NoL) + u_ks * spec);
}
