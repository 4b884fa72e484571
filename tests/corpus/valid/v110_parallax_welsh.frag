// Parallax mapping with offset limiting (Welsh 2004), GLSL 1.10, with an optional specular term.
#version 110

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

#define WITH_SPECULAR
#define BIAS (-0.5 * bumpScale)

vec2 parallaxOffset(vec2 uv, vec3 V)
{
    float h = texture2D(normalBumpMap, uv).a;
    return uv + (h * bumpScale + BIAS) * V.xy;
}

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    vec2 uv = parallaxOffset(texCoord, V);
    vec3 N = normalize(texture2D(normalBumpMap, uv).rgb * 2.0 - 1.0);
    vec3 color = texture2D(colorMap, uv).rgb * (ambient + lightColor * max(dot(N, L), 0.0));
#ifdef WITH_SPECULAR
    vec3 H = normalize(L + V);
    color += lightColor * pow(max(dot(N, H), 0.0), 24.0);
#endif
    gl_FragColor = vec4(color, 1.0);
}
