// the student's shade(): the shader panel replaces this chunk with the body they write
vec3 shade(vec3 n, vec3 l, vec3 v) {
return vec3(0.0);
}
