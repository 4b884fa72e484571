// Forward lighting over a uniform number of lights: a loop whose trip count is a uniform
// (cannot be unrolled for ps_2_0).
#version 120

#define MAX_LIGHTS 8

uniform int lightCount;
uniform vec3 lightPositions[MAX_LIGHTS];
uniform vec3 lightColors[MAX_LIGHTS];
uniform sampler2D colorMap;
uniform float ambient;

varying vec2 texCoord;
varying vec3 worldPosition;
varying vec3 worldNormal;

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 albedo = texture2D(colorMap, texCoord).rgb;
    vec3 total = vec3(ambient);
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightPositions[i] - worldPosition;
        float falloff = 1.0 / (1.0 + dot(toLight, toLight));
        total += lightColors[i] * max(dot(N, normalize(toLight)), 0.0) * falloff;
    }
    gl_FragColor = vec4(albedo * total, 1.0);
}
