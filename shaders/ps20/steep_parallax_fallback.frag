// smcheck: profile=ps_2_0
//
// Steep parallax mapping, ps_2_0 fallback: a fixed number of march steps, fully unrolled.
// Source: Morgan McGuire & Max McGuire, "Steep Parallax Mapping", I3D 2005 poster
// (http://graphics.cs.brown.edu/games/SteepParallax/).  The original marches a data-dependent
// number of steps (a ps_3_0 dynamic loop, see ps30/steep_parallax.frag).  ps_2_0 has no loops,
// so here the loop has a constant trip count and unrolls into STEPS fetches; the "stop at the
// first sample below the surface" test becomes arithmetic selects.
//
// Same surface as ps30/steep_parallax.frag when that shader is built with -DSTEPS=<same N>:
//   height in normalBumpMap.a, 1 = top; the ray starts at height 1 at texCoord and goes down by
//   1/STEPS per step while the uv moves by delta = V.xy * bumpScale / (V.z * STEPS).
//   The hit is the first sample whose height >= the ray height; sample STEPS (ray height 0) is
//   always a hit, so it is never fetched here.  hitUV receives exactly the same sequence of
//   "-= delta" updates as the loop's uv, so both shaders pick the same texel.
//
// ps_2_0 budget (64 ALU, 32 TEX, 12 temps, dependency order <= 3): each step costs 1 TEX and
// about 4 ALU (uv update, compare, select, hitUV update).  The march fetches are first-order
// dependent (computed coordinate) and the shading fetches at hitUV second-order.
// STEPS = 11 is the largest count the reference compiler accepts for ps_2_0
// (see tests/golden/refcompile/refcompile.json).
#version 120

#ifndef STEPS
#define STEPS 11
#endif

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
    float numSteps = float(STEPS);
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);

    vec2 uv = texCoord;            // where step i samples
    float height = 1.0;            // ray height at step i
    vec2 hitUV = texCoord;         // uv of the first sample at or below the surface
    float searching = 1.0;         // 1 until a hit was seen
#ifdef SMCHECK_HIT_OUTPUT
    float hitHeight = 1.0;         // smcheck bench: the ray height at hitUV
#endif

    for (int i = 0; i < STEPS; ++i) {
        float surface = texture2D(normalBumpMap, uv).a;
        searching = (surface >= height) ? 0.0 : searching;
        height -= stepHeight;
        uv -= delta;
        hitUV -= delta * searching;
#ifdef SMCHECK_HIT_OUTPUT
        hitHeight -= stepHeight * searching;
#endif
    }

#ifdef SMCHECK_HIT_OUTPUT
    gl_FragColor = vec4(hitUV, hitHeight, 1.0);   // smcheck bench: the hit, not a colour
#else
    vec3 N = normalize(texture2D(normalBumpMap, hitUV).rgb * 2.0 - 1.0);
    vec4 albedo = texture2D(colorMap, hitUV);
    gl_FragColor = vec4(shade(albedo.rgb, N, normalize(tsL)), albedo.a);
#endif
}
