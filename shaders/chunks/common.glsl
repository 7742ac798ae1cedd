// Named variants: a scene selects one with SPECULAR_MODEL / SHADING_FREQUENCY. A misspelt
// name is an undefined identifier in #if, which is a compile error, never a silent 0.
// Keep in step with SPECULAR_VARIANT and SHADING_VARIANT in src/shaderlib/features.ts.
#define SPECULAR_NONE 0
#define SPECULAR_PHONG 1
#define SPECULAR_BLINN 2
#define SHADING_FLAT 0
#define SHADING_GOURAUD 1
#define SHADING_PHONG 2

#include <fp16>
