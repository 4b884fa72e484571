// smcheck: profile=ps_3_0
//
// Steep parallax mapping with a dynamic loop.
// Source: Morgan McGuire & Max McGuire, "Steep Parallax Mapping", I3D 2005 poster
// (http://graphics.cs.brown.edu/games/SteepParallax/); step count mix(60, 10, N.V) as in the
// poster's shaders and Wolff's OpenGL Shading Language Cookbook port.
//
// The height field (normalBumpMap.a, 1 = top) is treated as a stack of 1/numSteps thick
// layers.  The ray enters at height 1 at texCoord and walks down one layer per step, moving
// the uv by delta = V.xy * bumpScale / (V.z * numSteps), until a sample is at or above the
// ray.  Grazing views (small V.z) get more steps.  The trip count depends on the texture, so
// this needs ps_3_0 dynamic flow control; ps20/steep_parallax_fallback.frag is the unrolled
// ps_2_0 version of the same march (build this one with -DSTEPS=N to compare the two).
//
// Fetches inside a data-dependent loop must not use implicit derivatives, so every fetch uses
// an explicit MIP level: the level the hardware would pick for the unshifted texCoord.  D3D9
// has no texture-size query, so the map's size in texels comes in as a uniform (left at 0 it
// gives LOD 0, the base level).
#version 330

#define MIN_STEPS 10.0
#define MAX_STEPS 60.0

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;           // e.g. 0.05
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 normalBumpMapSize;    // texels, e.g. (256, 256); used for the MIP level

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space

layout(location = 0) out vec4 fragColor;

// GL's isotropic LOD: log2 of the larger screen-space footprint, in texels.
float mipLevel(vec2 uv, vec2 mapSize)
{
    vec2 texels = uv * mapSize;
    vec2 dx = dFdx(texels);
    vec2 dy = dFdy(texels);
    return max(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0);
}

vec3 shade(vec3 albedo, vec3 N, vec3 L)
{
    return albedo * (ambient + lightColor * max(dot(N, L), 0.0));
}

void main()
{
    vec3 V = normalize(tsE);
    float lod = mipLevel(texCoord, normalBumpMapSize);
#ifdef STEPS
    float numSteps = float(STEPS);
#else
    float numSteps = floor(mix(MAX_STEPS, MIN_STEPS, V.z));    // whole steps: the last one lands on height 0
#endif
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);
    int maxSteps = int(numSteps);

    vec2 uv = texCoord;
    float height = 1.0;
    vec4 normalBump = textureLod(normalBumpMap, uv, lod);
    int i = 0;
    while (normalBump.a < height && i < maxSteps) {
        height -= stepHeight;
        uv -= delta;
        normalBump = textureLod(normalBumpMap, uv, lod);
        ++i;
    }

#ifdef SMCHECK_HIT_OUTPUT
    fragColor = vec4(uv, height, 1.0);   // smcheck bench: where the march stopped, not a colour
#else
    vec3 N = normalize(normalBump.rgb * 2.0 - 1.0);
    vec4 albedo = textureLod(colorMap, uv, lod);
    fragColor = vec4(shade(albedo.rgb, N, normalize(tsL)), albedo.a);
#endif
}
