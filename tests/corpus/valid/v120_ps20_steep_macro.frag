// ps_2_0 steep parallax: STEPS-count loop over normalBumpMap, unrolled by the compiler,
// colour and normal fetched at the selected hit.
#version 120

#ifndef STEPS
#define STEPS 6
#endif

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

void main()
{
    vec3 V = normalize(tsE);
    vec2 delta = V.xy * bumpScale / (V.z * float(STEPS));
    vec2 hitUV = texCoord - delta * float(STEPS);
    float found = 0.0;
    for (int i = 0; i < STEPS; ++i) {
        vec2 uv = texCoord - delta * float(i);
        float isHit = step(1.0 - float(i) / float(STEPS), texture2D(normalBumpMap, uv).a) * (1.0 - found);
        hitUV = mix(hitUV, uv, isHit);
        found = max(found, isHit);
    }
    vec3 N = normalize(texture2D(normalBumpMap, hitUV).rgb * 2.0 - 1.0);
    gl_FragColor = texture2D(colorMap, hitUV) * (ambient + max(dot(N, normalize(tsL)), 0.0)) * vec4(lightColor, 1.0);
}
