// Steep parallax (McGuire 2005) with a data-dependent while loop, explicit-LOD fetches
// (ARB_shader_texture_lod at 1.20) and a self-shadow march towards the light.
#version 120
#extension GL_ARB_shader_texture_lod : require

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform float mipBias;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

#define SELF_SHADOW 1

float shadowMarch(vec2 uv, float startHeight, vec3 L)
{
    float numSteps = mix(60.0, 10.0, L.z);
    float stepHeight = 1.0 / numSteps;
    vec2 delta = L.xy * bumpScale / (L.z * numSteps);
    float height = startHeight + 0.1 * stepHeight;
    float surface = startHeight;
    while (surface < height && height < 1.0) {
        height += stepHeight;
        uv += delta;
        surface = texture2DLod(normalBumpMap, uv, mipBias).a;
    }
    return float(surface < height);
}

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    float numSteps = mix(60.0, 10.0, V.z);
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);

    vec2 uv = texCoord;
    float height = 1.0;
    vec4 nb = texture2DLod(normalBumpMap, uv, mipBias);
    while (nb.a < height) {
        height -= stepHeight;
        uv -= delta;
        nb = texture2DLod(normalBumpMap, uv, mipBias);
    }

    vec3 N = normalize(nb.rgb * 2.0 - 1.0);
    float diffuse = max(dot(N, L), 0.0);
#if SELF_SHADOW
    if (diffuse > 0.0)
        diffuse *= shadowMarch(uv, nb.a, L);
#endif
    vec3 albedo = texture2DLod(colorMap, uv, mipBias).rgb;
    gl_FragColor = vec4(albedo * (ambient + lightColor * diffuse), 1.0);
}
