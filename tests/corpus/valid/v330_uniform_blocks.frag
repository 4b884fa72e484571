// Uniforms in std140 blocks, as luma.gl declares them: an instance name, a block without one,
// a member that repeats 'uniform', and a run-time index into a struct array inside a block.
#version 330

struct Light {
    vec3 color;
    vec3 direction;
};

layout(std140) uniform materialUniforms {
    uniform float shininess;
    vec3 tint;
} material;

layout(std140) uniform lightingUniforms {
    int lightCount;
    Light lights[3];
} lighting;

layout(std140) uniform frameUniforms {
    vec2 viewportSize;
};

uniform sampler2D baseMap;

in vec2 uv;
in vec3 normal;
out vec4 color;

void main()
{
    vec3 n = normalize(normal);
    vec3 base = texture(baseMap, uv + 0.5 / viewportSize).rgb * material.tint;
    vec3 lit = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        if (i >= lighting.lightCount) break;
        Light light = lighting.lights[i];
        lit += light.color * pow(max(dot(n, light.direction), 0.0), material.shininess);
    }
    color = vec4(base * lit, 1.0);
}
