// Relief mapping (Policarpo, Oliveira & Comba 2005): linear search, then binary search.
#version 120

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

const int LINEAR_STEPS = 10;
const int BINARY_STEPS = 5;

float depthAt(vec2 uv)
{
    return 1.0 - texture2D(normalBumpMap, uv).a;
}

void main()
{
    vec3 V = normalize(tsE);
    vec2 ray = V.xy * bumpScale / V.z;
    float size = 1.0 / float(LINEAR_STEPS);
    float depth = 0.0;
    for (int i = 0; i < LINEAR_STEPS; i++) {
        if (depth < depthAt(texCoord - ray * depth))
            depth += size;
    }
    depth -= size;
    for (int i = 0; i < BINARY_STEPS; i++) {
        size *= 0.5;
        depth += (depth < depthAt(texCoord - ray * depth)) ? size : -size;
    }
    vec2 uv = texCoord - ray * depth;
    vec3 N = normalize(texture2D(normalBumpMap, uv).rgb * 2.0 - 1.0);
    vec3 albedo = texture2D(colorMap, uv).rgb;
    gl_FragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
