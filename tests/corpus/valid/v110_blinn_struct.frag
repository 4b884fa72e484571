// Blinn-Phong with a light struct and attenuation; structs passed to helper functions.
#version 110

struct PointLight {
    vec3 position;
    vec3 color;
    vec3 attenuation;   // constant, linear, quadratic
};

uniform PointLight light;
uniform sampler2D colorMap;
uniform float shininess;

varying vec2 texCoord;
varying vec3 worldPosition;
varying vec3 worldNormal;
varying vec3 eyePosition;

float attenuate(PointLight l, float dist)
{
    return 1.0 / (l.attenuation.x + l.attenuation.y * dist + l.attenuation.z * dist * dist);
}

vec3 blinn(PointLight l, vec3 P, vec3 N, vec3 V, vec3 albedo)
{
    vec3 toLight = l.position - P;
    float dist = length(toLight);
    vec3 L = toLight / dist;
    vec3 H = normalize(L + V);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(N, H), 0.0), shininess);
    return (albedo * diffuse + vec3(specular)) * l.color * attenuate(l, dist);
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 V = normalize(eyePosition - worldPosition);
    vec3 albedo = texture2D(colorMap, texCoord).rgb;
    gl_FragColor = vec4(blinn(light, worldPosition, N, V, albedo), 1.0);
}
