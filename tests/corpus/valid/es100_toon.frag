// Toon shading with a constant band table, GLSL ES 1.00.
#version 100
precision mediump float;

uniform sampler2D colorMap;
uniform vec3 lightColor;

varying vec2 texCoord;
varying vec3 tsL;
varying vec3 normalVS;

const int BANDS = 4;

float quantise(float intensity)
{
    // thresholds, top band first
    float level = 0.15;
    if (intensity > 0.95) level = 1.0;
    else if (intensity > 0.5) level = 0.7;
    else if (intensity > 0.25) level = 0.4;
    return level;
}

void main()
{
    vec3 N = normalize(normalVS);
    float intensity = max(dot(N, normalize(tsL)), 0.0);
    float shade = quantise(intensity);
    shade = floor(shade * float(BANDS) + 0.5) / float(BANDS);
    gl_FragColor = vec4(texture2D(colorMap, texCoord).rgb * lightColor * shade, 1.0);
}
