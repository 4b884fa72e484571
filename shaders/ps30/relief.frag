// smcheck: profile=ps_3_0
//
// Relief mapping: linear search for the first sample under the surface, then a binary search
// between the last two samples.
// Source: Fabio Policarpo, Manuel M. Oliveira & Joao L. D. Comba, "Real-Time Relief Mapping on
// Arbitrary Polygonal Surfaces", I3D 2005.
//
// Same height convention as the steep parallax shaders (normalBumpMap.a, 1 = top), so the
// ray depth below the top is 1 - height.  The ray crosses the whole height field over the uv
// offset V.xy * bumpScale / V.z.  The linear search has a fixed trip count and no early exit
// (it only remembers the first hit), so its fetches stay in uniform control flow and may use
// implicit derivatives.  Each binary step's coordinate depends on the previous fetch, which is
// what a ps_2_0 dependency chain (at most 3rd order) cannot express.
#version 330

#ifndef LINEAR_STEPS
#define LINEAR_STEPS 16
#endif
#ifndef BINARY_STEPS
#define BINARY_STEPS 6
#endif

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space

layout(location = 0) out vec4 fragColor;

// Ray depth (0 = top, 1 = bottom) at which the ray texCoord - rayOffset * depth meets the surface.
float intersectRelief(vec2 rayOffset)
{
    float layer = 1.0 / float(LINEAR_STEPS);
    float depth = 0.0;
    float bestDepth = 1.0;
    for (int i = 0; i < LINEAR_STEPS - 1; ++i) {
        depth += layer;
        float surfaceDepth = 1.0 - texture(normalBumpMap, texCoord - rayOffset * depth).a;
        if (bestDepth > 0.996 && depth >= surfaceDepth)   // 0.996: "no hit yet"
            bestDepth = depth;
    }

    depth = bestDepth;
    float size = layer;
    for (int i = 0; i < BINARY_STEPS; ++i) {
        size *= 0.5;
        float surfaceDepth = 1.0 - texture(normalBumpMap, texCoord - rayOffset * depth).a;
        if (depth >= surfaceDepth) {   // under the surface: remember, step back
            bestDepth = depth;
            depth -= 2.0 * size;
        }
        depth += size;
    }
    return bestDepth;
}

void main()
{
    vec3 V = normalize(tsE);
    vec2 rayOffset = V.xy * bumpScale / V.z;
    float depth = intersectRelief(rayOffset);
    vec2 uv = texCoord - rayOffset * depth;

#ifdef SMCHECK_HIT_OUTPUT
    fragColor = vec4(uv, 1.0 - depth, 1.0);   // smcheck bench: the hit and its height, not a colour
#else
    vec3 N = normalize(texture(normalBumpMap, uv).rgb * 2.0 - 1.0);
    vec4 albedo = texture(colorMap, uv);
    float diffuse = max(dot(N, normalize(tsL)), 0.0);
    fragColor = vec4(albedo.rgb * (ambient + lightColor * diffuse), albedo.a);
#endif
}
