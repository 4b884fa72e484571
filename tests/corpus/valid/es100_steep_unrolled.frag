// Steep parallax, ps_2_0-style fallback in GLSL ES 1.00: 8 steps, a constant-count loop
// (ES 1.00 Appendix A only allows such loops anyway), selects instead of an early exit.
#version 100
precision highp float;

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

const int STEPS = 8;

void main()
{
    vec3 V = normalize(tsE);
    float stepHeight = 1.0 / float(STEPS);
    vec2 delta = V.xy * bumpScale / (V.z * float(STEPS));
    vec2 uv = texCoord;
    vec2 hitUV = texCoord;
    float height = 1.0;
    float searching = 1.0;
    for (int i = 0; i < STEPS; i++) {
        float surface = texture2D(normalBumpMap, uv).a;
        searching *= 1.0 - step(height, surface);
        height -= stepHeight;
        uv -= delta;
        hitUV -= delta * searching;
    }
    vec3 N = normalize(texture2D(normalBumpMap, hitUV).rgb * 2.0 - 1.0);
    vec3 albedo = texture2D(colorMap, hitUV).rgb;
    gl_FragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
