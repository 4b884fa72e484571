// smcheck: profile=ps_3_0
//
// The ground truth of `smcheck bench`: the height field of a scene marched densely, then shaded
// like the shipped techniques.  Run in the interpreter at fp64, so the error of a technique is
// its distance from the surface itself, not from another shader.
//
// March: REF_OUTER x REF_INNER linear steps (default 16 x 64 = 1024) of 1/1024 in height, then
// REF_BINARY (16) halvings of the last interval, i.e. the first crossing to about 2^-26 in height.
// ps_3_0 allows at most 255 iterations per loop, so the linear search is two nested loops instead
// of one reference-only setting: the program stays a legal ps_3_0 shader (smcheck budget counts
// it: at most 32 274 executed slots, within the 65 536 of ps_3_0) and runs under the
// profile's own run-time limits.  Each sample's uv is computed from its
// step number, not accumulated, so nothing drifts over 1024 steps.
//
// Surface: the same one the dynamic loops march, the height map at the MIP level of the
// unshifted texCoord (GL's isotropic LOD; heightMapSize in texels, 0 = base level).  The shading
// fetches at the hit use that level too, or with -DREF_IMPLICIT_LOD the implicit LOD of the hit uv,
// as the techniques that shade with texture() do: each technique is compared with the true hit
// shaded by its own LOD rule, so the colour error is the march's, not the LOD rule's.
//
// Outputs: fragColor = the shaded hit; refHit = (hit uv, hit height, exit height), where the exit
// height is the ray height at which the ray leaves the first solid region it entered (the far side
// of a thin stroke or strand; 0 if it never does); refRay = (texCoord, the ray's uv offset from
// height 1 to 0).  A technique whose hit lies beyond the exit missed the first intersection.
#version 330

#ifndef REF_OUTER
#define REF_OUTER 16
#endif
#ifndef REF_INNER
#define REF_INNER 64
#endif
#ifndef REF_BINARY
#define REF_BINARY 16
#endif
#define ROOT_DARKENING 0.7         // as ps30/fur.frag

#ifdef REF_FUR
#define HEIGHT_MAP furMap          // rgb = strand tint, a = strand height
#else
#define HEIGHT_MAP normalBumpMap   // rgb = normal * 0.5 + 0.5, a = height, 1 = top
#endif

uniform sampler2D HEIGHT_MAP;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 heightMapSize;        // texels, for the MIP level

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 refHit;
layout(location = 2) out vec4 refRay;

float mipLevel(vec2 uv, vec2 mapSize)
{
    vec2 texels = uv * mapSize;
    vec2 dx = dFdx(texels);
    vec2 dy = dFdy(texels);
    return max(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0);
}

// True when the ray point at `depth` (0 = top, 1 = bottom) is at or under the surface.
bool under(vec2 rayOffset, float depth, float lod)
{
    return textureLod(HEIGHT_MAP, texCoord - rayOffset * depth, lod).a >= 1.0 - depth;
}

void main()
{
    vec3 V = normalize(tsE);
    float lod = mipLevel(texCoord, heightMapSize);
    vec2 rayOffset = V.xy * bumpScale / V.z;      // uv shift from the top to the bottom
    float layer = 1.0 / float(REF_OUTER * REF_INNER);

    // Linear search: the first step at or under the surface (step 1024, depth 1, always is).
    int steps = 0;
    bool hit = under(rayOffset, 0.0, lod);
    for (int outer = 0; outer < REF_OUTER; ++outer) {
        if (hit)
            break;
        for (int inner = 0; inner < REF_INNER; ++inner) {
            ++steps;
            hit = under(rayOffset, float(steps) * layer, lod);
            if (hit)
                break;
        }
    }

    // Binary search between the last step above and the first step under the surface.
    float below = float(steps) * layer;
    float above = max(below - layer, 0.0);
    if (steps > 0) {
        for (int i = 0; i < REF_BINARY; ++i) {
            float middle = 0.5 * (above + below);
            if (under(rayOffset, middle, lod))
                below = middle;
            else
                above = middle;
        }
    }

    // Exit: the first step after the hit where the ray is above the surface again.
    int exitSteps = 0;
    bool inside = true;
    for (int outer = 0; outer < REF_OUTER; ++outer) {
        if (!inside)
            break;
        for (int inner = 0; inner < REF_INNER; ++inner) {
            ++exitSteps;
            float depth = below + float(exitSteps) * layer;
            inside = depth < 1.0 && under(rayOffset, depth, lod);
            if (!inside)
                break;
        }
    }
    float exitDepth = min(below + float(exitSteps) * layer, 1.0);

    vec2 uv = texCoord - rayOffset * below;
    refHit = vec4(uv, 1.0 - below, 1.0 - exitDepth);
    refRay = vec4(texCoord, rayOffset);

#ifdef REF_IMPLICIT_LOD
    // Shading fetches with implicit derivatives, as the techniques that use texture() at the hit.
    vec4 surface = texture(HEIGHT_MAP, uv);
    vec4 base = texture(colorMap, uv);
#else
    vec4 surface = textureLod(HEIGHT_MAP, uv, lod);
    vec4 base = textureLod(colorMap, uv, lod);
#endif
#ifdef REF_FUR
    // As ps30/fur.frag: strands darker the deeper the hit, bare skin where the ray reached 0.
    float occlusion = 1.0 - ROOT_DARKENING * below;
    vec3 albedo = surface.a > 0.0 ? base.rgb * surface.rgb * occlusion : base.rgb * (1.0 - ROOT_DARKENING);
    fragColor = vec4(albedo * (ambient + lightColor * max(normalize(tsL).z, 0.0)), 1.0);
#else
    // As the bricks techniques: diffuse with the normal map's normal at the hit.
    vec3 N = normalize(surface.rgb * 2.0 - 1.0);
    float diffuse = max(dot(N, normalize(tsL)), 0.0);
    fragColor = vec4(base.rgb * (ambient + lightColor * diffuse), base.a);
#endif
}
