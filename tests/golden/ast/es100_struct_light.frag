#version 100
// GLSL ES 1.00: precision statements, a struct light, arrays and a fur-shell style loop.
precision mediump float;
precision highp int;

struct Attenuation {
    float constant, linear;
};

struct Light {
    highp vec3 position;
    lowp vec3 color;
    Attenuation att;
};

uniform Light lights[2];
uniform sampler2D furMap;
uniform samplerCube envMap;
varying highp vec3 worldPos;
varying mediump vec3 worldNormal;
varying vec2 uv;

float attenuate(const in Attenuation a, float d) { return 1.0 / (a.constant + a.linear * d); }

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 2; i++) {
        vec3 toLight = lights[i].position - worldPos;
        float dist = length(toLight);
        sum += lights[i].color * max(dot(n, toLight / dist), 0.0) * attenuate(lights[i].att, dist);
    }
    float density = texture2D(furMap, uv * 4.0).r;
    if (density < 0.25) discard;
    vec3 env = textureCube(envMap, reflect(-normalize(worldPos), n)).rgb;
    gl_FragColor = vec4(mix(sum, env, 0.1), density);
}
