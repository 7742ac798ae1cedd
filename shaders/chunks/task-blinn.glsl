// the lab's solution of the blinn task
vec3 shade(vec3 n, vec3 l, vec3 v) {
float NoL = dot(n, l);
vec3 h = normalize(l + v);
float spec = NoL > 0.0 ? specularLobe(dot(n, h), u_shininess) : 0.0;
return u_light * (u_kd * lambertTerm(NoL) + u_ks * spec);
}
