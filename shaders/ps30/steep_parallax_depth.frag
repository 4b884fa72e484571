// smcheck: profile=ps_3_0
//
// Steep parallax mapping that writes the depth of the point it found (correct silhouettes and
// intersections with other geometry).
// Source: Morgan McGuire & Max McGuire, "Steep Parallax Mapping", I3D 2005 poster
// (http://graphics.cs.brown.edu/games/SteepParallax/): gl_FragDepth = 1 / (z + ray distance).
//
// March: as ps30/steep_parallax.frag.  Depth: the hit lies behind the polygon, on the same
// eye ray, at ray distance t = (1 - hitHeight) * depth / V.z, where depth = bumpScale *
// worldUnitsPerUV is the height field's thickness in eye-space units.  Eye-space depth grows
// linearly along an eye ray, so the hit's depth is z' = z * (1 + t / |tsE|).
// Depth range: with a standard perspective projection (near n, far f) and glDepthRange(0, 1),
// window depth is f/(f-n) - f*n/((f-n) z'), i.e. an affine map of McGuire's 1/z'.  At t = 0
// this reproduces the rasterised depth of the polygon, so unbumped texels keep their depth.
#version 330

#define MIN_STEPS 10.0
#define MAX_STEPS 60.0

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 normalBumpMapSize;    // texels; used for the MIP level (0 gives the base level)
uniform float worldUnitsPerUV;     // eye-space length of one uv unit on the surface (quad size / uv scale)
uniform float nearPlane;           // the camera's projection
uniform float farPlane;

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space
in float eyeDepth;                 // the polygon's distance along the view axis

layout(location = 0) out vec4 fragColor;

float mipLevel(vec2 uv, vec2 mapSize)
{
    vec2 texels = uv * mapSize;
    vec2 dx = dFdx(texels);
    vec2 dy = dFdy(texels);
    return max(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0);
}

// Window depth in [0, 1] of eye-space depth z for the standard perspective projection.
float windowDepth(float z)
{
    return farPlane / (farPlane - nearPlane) - farPlane * nearPlane / ((farPlane - nearPlane) * z);
}

void main()
{
    vec3 V = normalize(tsE);
    float lod = mipLevel(texCoord, normalBumpMapSize);
    float numSteps = floor(mix(MAX_STEPS, MIN_STEPS, V.z));
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);

    vec2 uv = texCoord;
    float height = 1.0;
    vec4 normalBump = textureLod(normalBumpMap, uv, lod);
    int i = 0;
    while (normalBump.a < height && i < int(numSteps)) {
        height -= stepHeight;
        uv -= delta;
        normalBump = textureLod(normalBumpMap, uv, lod);
        ++i;
    }

    float rayDistance = (1.0 - height) * bumpScale * worldUnitsPerUV / V.z;
    gl_FragDepth = windowDepth(eyeDepth * (1.0 + rayDistance / length(tsE)));

    vec3 N = normalize(normalBump.rgb * 2.0 - 1.0);
    vec4 albedo = textureLod(colorMap, uv, lod);
    float diffuse = max(dot(N, normalize(tsL)), 0.0);
    fragColor = vec4(albedo.rgb * (ambient + lightColor * diffuse), albedo.a);
}
