// the lab's solution of the spot task
vec3 shade(vec3 n, vec3 l, vec3 v) {
float cosA = dot(-l, u_spotDir);
float k = cosA >= u_spotCosCutoff && cosA > 0.0 ? pow(cosA, u_spotExponent) : 0.0;
return k * u_kd * u_light * lambertTerm(dot(n, l));
}
