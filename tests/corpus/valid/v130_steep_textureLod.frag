// Steep parallax with textureLod and a for loop with an early break, GLSL 1.30.
#version 130

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform float lod;               // MIP level chosen by the application

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;

out vec4 fragColor;

void main()
{
    vec3 V = normalize(tsE);
    int numSteps = int(mix(60.0, 10.0, V.z));
    float stepHeight = 1.0 / float(numSteps);
    vec2 delta = V.xy * bumpScale / (V.z * float(numSteps));
    vec2 uv = texCoord;
    float height = 1.0;
    vec4 nb = textureLod(normalBumpMap, uv, lod);
    for (int i = 0; i < numSteps; ++i) {
        if (nb.a >= height)
            break;
        height -= stepHeight;
        uv -= delta;
        nb = textureLod(normalBumpMap, uv, lod);
    }
    vec3 N = normalize(nb.rgb * 2.0 - 1.0);
    vec3 albedo = textureLod(colorMap, uv, lod).rgb;
    fragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
