// smcheck: profile=ps_3_0
//
// Fur / grass: the steep parallax march over a strand texture (one pass, no shell geometry).
// Source: Morgan McGuire & Max McGuire, "Steep Parallax Mapping", I3D 2005 poster
// (http://graphics.cs.brown.edu/games/SteepParallax/), which shows one-pass fur and grass
// with the same march; the shading below is this project's own simple version.
//
// furMap.a is the strand height (1 = tip, 0 = skin), furMap.rgb the strand tint.  The ray
// marches down from the tips exactly like ps30/steep_parallax.frag; the first strand it meets
// is shaded, darker the deeper it is (cheap self-occlusion); a ray that reaches the bottom
// sees the skin in colorMap.
#version 330

#define MIN_STEPS 10.0
#define MAX_STEPS 60.0
#define ROOT_DARKENING 0.7         // how much darker a strand is at the skin than at its tip

uniform sampler2D furMap;          // rgb = strand tint, a = strand height, 1 = tip
uniform sampler2D colorMap;        // skin / base colour
uniform float bumpScale;           // fur length in uv units
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 furMapSize;           // texels; used for the MIP level (0 gives the base level)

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

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    float lod = mipLevel(texCoord, furMapSize);
#ifdef STEPS
    float numSteps = float(STEPS);             // smcheck bench: a fixed step count
#else
    float numSteps = floor(mix(MAX_STEPS, MIN_STEPS, V.z));
#endif
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);

    vec2 uv = texCoord;
    float height = 1.0;
    vec4 strand = textureLod(furMap, uv, lod);
    int i = 0;
    while (strand.a < height && i < int(numSteps)) {
        height -= stepHeight;
        uv -= delta;
        strand = textureLod(furMap, uv, lod);
        ++i;
    }

    vec4 base = textureLod(colorMap, uv, lod);
    float occlusion = 1.0 - ROOT_DARKENING * (1.0 - height);
    bool hitStrand = strand.a > 0.0;
    vec3 albedo = hitStrand ? base.rgb * strand.rgb * occlusion : base.rgb * (1.0 - ROOT_DARKENING);
    float diffuse = max(L.z, 0.0);              // strands lit like the underlying surface
#ifdef SMCHECK_HIT_OUTPUT
    fragColor = vec4(uv, height, 1.0);   // smcheck bench: where the march stopped, not a colour
#else
    fragColor = vec4(albedo * (ambient + lightColor * diffuse), 1.0);
#endif
}
