// smcheck: profile=ps_2_0
//
// Parallax mapping with offset limiting, offset additionally scaled by N.V.
// Sources: Welsh 2004 (offset limiting, see parallax_offset_limit.frag); the N.V scaling is the
// variant McGuire & McGuire describe on the Steep Parallax Mapping page (I3D 2005 poster),
// credited there to a flipcode forum suggestion: multiplying the offset by N.V = V.z (tangent
// space) shrinks the shift where the view is grazing, which reduces texture swimming on steep
// height gradients at the cost of a flatter look.
#version 120

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;                  // eye - P, tangent space, not normalised
varying vec3 tsL;

vec3 shade(vec3 albedo, vec3 N, vec3 L)
{
    return albedo * (ambient + lightColor * max(dot(N, L), 0.0));
}

void main()
{
    vec3 V = normalize(tsE);
    float height = texture2D(normalBumpMap, texCoord).a;
    float offset = (height - 0.5) * bumpScale;
    vec2 uv = texCoord + offset * V.xy * V.z;               // N.V = V.z in tangent space

#ifdef SMCHECK_HIT_OUTPUT
    gl_FragColor = vec4(uv, height, 1.0);   // smcheck bench: the shifted uv, not a colour
#else
    vec3 N = normalize(texture2D(normalBumpMap, uv).rgb * 2.0 - 1.0);
    vec4 albedo = texture2D(colorMap, uv);
    gl_FragColor = vec4(shade(albedo.rgb, N, normalize(tsL)), albedo.a);
#endif
}
