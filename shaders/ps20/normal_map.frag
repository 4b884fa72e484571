// smcheck: profile=ps_2_0
//
// Normal mapping (Blinn 1978 "Simulation of Wrinkled Surfaces"; tangent-space normal maps as in
// Cohen, Olano & Manocha 1998 / Peercy, Airey & Cabral 1997).
// The baseline of the technique family: no parallax, one independent normal fetch, one colour fetch.
#version 120

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height (unused here)
uniform sampler2D colorMap;        // albedo
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsL;                  // towards the light, tangent space

vec3 shade(vec3 albedo, vec3 N, vec3 L)
{
    return albedo * (ambient + lightColor * max(dot(N, L), 0.0));
}

void main()
{
    vec3 N = normalize(texture2D(normalBumpMap, texCoord).rgb * 2.0 - 1.0);
    vec3 L = normalize(tsL);
    vec4 albedo = texture2D(colorMap, texCoord);
#ifdef SMCHECK_HIT_OUTPUT
    gl_FragColor = vec4(texCoord, 1.0, 1.0);   // smcheck bench: no parallax, the polygon at height 1
#else
    gl_FragColor = vec4(shade(albedo.rgb, N, L), albedo.a);
#endif
}
