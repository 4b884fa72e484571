// Marble from octaves of a 3D noise texture (constant-count loop).
#version 110

uniform sampler3D noiseVolume;
uniform vec3 veinColor;
uniform vec3 stoneColor;
uniform float noiseScale;

varying vec3 worldPosition;

#define OCTAVES 4

float turbulence(vec3 p)
{
    float sum = 0.0;
    float amplitude = 0.5;
    for (int i = 0; i < OCTAVES; i++) {
        sum += amplitude * abs(texture3D(noiseVolume, p).r * 2.0 - 1.0);
        p *= 2.0;
        amplitude *= 0.5;
    }
    return sum;
}

void main()
{
    vec3 p = worldPosition * noiseScale;
    float marble = sin(p.x * 6.0 + turbulence(p) * 8.0) * 0.5 + 0.5;
    gl_FragColor = vec4(mix(veinColor, stoneColor, marble), 1.0);
}
