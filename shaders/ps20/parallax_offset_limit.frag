// smcheck: profile=ps_2_0
//
// Parallax mapping with offset limiting.
// Source: Terry Welsh, "Parallax Mapping with Offset Limiting: A Per-Pixel Approximation of
// Uneven Surfaces", Infiscape Corp., January 2004 (builds on Kaneko et al. 2001).
//
// Classic parallax shifts the texture coordinate by h * V.xy / V.z, which explodes at grazing
// angles.  Welsh drops the divide by V.z, so the shift never exceeds the scaled height.  The
// height is remapped to h * scale + bias with bias = -scale / 2, so mid-height stays in place.
// One independent height fetch, then all other fetches at the shifted coordinate
// (first-order dependent reads, fine for ps_2_0).
#version 120

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;           // e.g. 0.05
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;                  // eye - P, tangent space, not normalised
varying vec3 tsL;                  // towards the light, tangent space

vec3 shade(vec3 albedo, vec3 N, vec3 L)
{
    return albedo * (ambient + lightColor * max(dot(N, L), 0.0));
}

void main()
{
    vec3 V = normalize(tsE);
    float height = texture2D(normalBumpMap, texCoord).a;
    float offset = height * bumpScale - 0.5 * bumpScale;    // Welsh: scale and bias
    vec2 uv = texCoord + offset * V.xy;                     // offset limited: no / V.z

#ifdef SMCHECK_HIT_OUTPUT
    gl_FragColor = vec4(uv, height, 1.0);   // smcheck bench: the shifted uv, not a colour
#else
    vec3 N = normalize(texture2D(normalBumpMap, uv).rgb * 2.0 - 1.0);
    vec4 albedo = texture2D(colorMap, uv);
    gl_FragColor = vec4(shade(albedo.rgb, N, normalize(tsL)), albedo.a);
#endif
}
