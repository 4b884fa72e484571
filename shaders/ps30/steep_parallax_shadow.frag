// smcheck: profile=ps_3_0
//
// Steep parallax mapping with self-shadowing: a second march from the hit point towards the light.
// Source: Morgan McGuire & Max McGuire, "Steep Parallax Mapping", I3D 2005 poster
// (http://graphics.cs.brown.edu/games/SteepParallax/).
//
// View march: as ps30/steep_parallax.frag (height in normalBumpMap.a, 1 = top, march down
// from 1 with delta = V.xy * bumpScale / (V.z * numSteps)).
// Shadow march: from the hit, climb towards the light with the same layer idea; start a tenth
// of a layer above the hit (avoids self-intersection acne) and stop when the ray leaves the top
// of the height field (lit) or a sample rises above the ray (shadowed).  Only texels that face
// the light march.
#version 330

#define MIN_STEPS 10.0
#define MAX_STEPS 60.0
#define SHADOW_BIAS 0.1           // in layers

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 normalBumpMapSize;    // texels; used for the MIP level (0 gives the base level)

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space

layout(location = 0) out vec4 fragColor;

float mipLevel(vec2 uv, vec2 mapSize)
{
    vec2 texels = uv * mapSize;
    vec2 dx = dFdx(texels);
    vec2 dy = dFdy(texels);
    return max(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0);
}

// Marches down from height 1 along -dir; returns the hit uv, the normal/bump sample there in nb.
vec2 marchView(vec3 dir, float lod, out vec4 nb)
{
    float numSteps = floor(mix(MAX_STEPS, MIN_STEPS, dir.z));
    float stepHeight = 1.0 / numSteps;
    vec2 delta = dir.xy * bumpScale / (dir.z * numSteps);
    vec2 uv = texCoord;
    float height = 1.0;
    nb = textureLod(normalBumpMap, uv, lod);
    for (int i = 0; i < int(numSteps) && nb.a < height; ++i) {
        height -= stepHeight;
        uv -= delta;
        nb = textureLod(normalBumpMap, uv, lod);
    }
    return uv;
}

// 1 when the light reaches (uv, surfaceHeight), 0 when the height field blocks it.
float lightVisibility(vec2 uv, float surfaceHeight, vec3 L, float lod)
{
    float numSteps = floor(mix(MAX_STEPS, MIN_STEPS, L.z));
    float stepHeight = 1.0 / numSteps;
    vec2 delta = L.xy * bumpScale / (L.z * numSteps);
    float height = surfaceHeight + SHADOW_BIAS * stepHeight;
    float sampled = surfaceHeight;
    while (sampled < height && height < 1.0) {
        height += stepHeight;
        uv += delta;
        sampled = textureLod(normalBumpMap, uv, lod).a;
    }
    return sampled < height ? 1.0 : 0.0;
}

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    float lod = mipLevel(texCoord, normalBumpMapSize);

    vec4 normalBump;
    vec2 uv = marchView(V, lod, normalBump);
    vec3 N = normalize(normalBump.rgb * 2.0 - 1.0);
    vec4 albedo = textureLod(colorMap, uv, lod);

    float diffuse = max(dot(N, L), 0.0);
    float visibility = diffuse > 0.0 ? lightVisibility(uv, normalBump.a, L, lod) : 0.0;
    vec3 color = albedo.rgb * (ambient + lightColor * diffuse * visibility);
    fragColor = vec4(color, albedo.a);
}
