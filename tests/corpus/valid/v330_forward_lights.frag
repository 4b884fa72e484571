// Forward+ style accumulation over a uniform light count with a struct array, GLSL 3.30.
#version 330

#define MAX_LIGHTS 16

struct Light {
    vec3 position;
    float radius;
    vec3 color;
};

uniform Light lights[MAX_LIGHTS];
uniform int lightCount;
uniform sampler2D colorMap;
uniform float ambient;

in vec2 texCoord;
in vec3 worldPosition;
in vec3 worldNormal;

layout(location = 0) out vec4 fragColor;

float windowedFalloff(float dist, float radius)
{
    float x = clamp(1.0 - pow(dist / radius, 4.0), 0.0, 1.0);
    return x * x / (dist * dist + 1.0);
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 albedo = texture(colorMap, texCoord).rgb;
    vec3 total = vec3(ambient);
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lights[i].position - worldPosition;
        float dist = length(toLight);
        total += lights[i].color * max(dot(N, toLight / dist), 0.0) * windowedFalloff(dist, lights[i].radius);
    }
    fragColor = vec4(albedo * total, 1.0);
}
