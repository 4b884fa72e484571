// Steep parallax written out by hand for ps_2_0 (4 steps, macro per step), GLSL 1.10.
#version 110

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

// (no line continuations before GLSL 1.30, so the macro is one line)
#define STEP(K) surface = texture2D(normalBumpMap, uv).a; searching = (surface >= 1.0 - (K) * 0.25) ? 0.0 : searching; uv -= delta; hitUV -= delta * searching;

void main()
{
    vec3 V = normalize(tsE);
    vec2 delta = V.xy * bumpScale / (V.z * 4.0);
    vec2 uv = texCoord;
    vec2 hitUV = texCoord;
    float searching = 1.0;
    float surface;
    STEP(0.0)
    STEP(1.0)
    STEP(2.0)
    STEP(3.0)
    vec3 N = normalize(texture2D(normalBumpMap, hitUV).rgb * 2.0 - 1.0);
    vec3 albedo = texture2D(colorMap, hitUV).rgb;
    gl_FragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
