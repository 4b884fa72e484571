// Procedural wood rings, more than 64 arithmetic operations and no texture fetch.
#version 120

uniform vec3 lightColor;
uniform vec3 ringColorA;
uniform vec3 ringColorB;
uniform float ringScale;
uniform float time;

varying vec3 worldPosition;
varying vec3 worldNormal;
varying vec3 eyePosition;

float hash(vec2 p)
{
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453);
}

float valueNoise(vec2 p)
{
    vec2 i = floor(p);
    vec2 f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    float a = hash(i);
    float b = hash(i + vec2(1.0, 0.0));
    float c = hash(i + vec2(0.0, 1.0));
    float d = hash(i + vec2(1.0, 1.0));
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

void main()
{
    vec2 p = worldPosition.xz * ringScale;
    float n = valueNoise(p * 3.0) * 0.5 + valueNoise(p * 7.0) * 0.25 + valueNoise(p * 13.0) * 0.125;
    float radius = length(p + vec2(n * 0.4, n * 0.3));
    float rings = fract(radius * 8.0 + n + 0.05 * sin(time));
    rings = smoothstep(0.0, 0.3, rings) * (1.0 - smoothstep(0.7, 1.0, rings));
    vec3 albedo = mix(ringColorA, ringColorB, rings);
    vec3 N = normalize(worldNormal + vec3(n - 0.5) * 0.2);
    vec3 V = normalize(eyePosition - worldPosition);
    vec3 L = normalize(vec3(0.3, 0.8, 0.5));
    vec3 H = normalize(L + V);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(N, H), 0.0), 40.0) * (0.3 + 0.7 * rings);
    gl_FragColor = vec4(albedo * (0.2 + diffuse * lightColor) + specular * lightColor, 1.0);
}
