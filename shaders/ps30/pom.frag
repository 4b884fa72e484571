// smcheck: profile=ps_3_0
//
// Parallax occlusion mapping: dynamic number of linear steps, then the intersection of the ray
// with the line between the last two height samples.
// Source: Natalya Tatarchuk, "Dynamic Parallax Occlusion Mapping with Approximate Soft
// Shadows", I3D 2006 (ATI ToyShop demo; DirectX SDK sample ParallaxOcclusionMapping).
//
// Same height convention as the steep parallax shaders (normalBumpMap.a, 1 = top).  The step
// count drops from maxSamples to minSamples as the view turns towards the normal.  The texture
// derivatives are taken once from the unshifted texCoord, outside the loop, and every fetch in
// the loop passes them explicitly (textureGrad): a data-dependent loop has no implicit
// derivatives.
#version 330

uniform sampler2D normalBumpMap;   // rgb = normal * 0.5 + 0.5, a = height in [0,1], 1 = top
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform int minSamples;            // e.g. 8
uniform int maxSamples;            // e.g. 50

in vec2 texCoord;
in vec3 tsE;                       // eye - P, tangent space, not normalised
in vec3 tsL;                       // towards the light, tangent space

layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 V = normalize(tsE);
    vec2 dx = dFdx(texCoord);
    vec2 dy = dFdy(texCoord);

    int numSteps = int(mix(float(maxSamples), float(minSamples), V.z));
    float stepHeight = 1.0 / float(numSteps);
    vec2 maxOffset = V.xy * bumpScale / V.z;     // uv shift from height 1 to height 0
    vec2 delta = maxOffset * stepHeight;

    float rayHeight = 1.0;
    float previousRayHeight = 1.0;
    float surface = textureGrad(normalBumpMap, texCoord, dx, dy).a;
    float previousSurface = surface;
    vec2 uv = texCoord;
    int i = 0;
    while (i < numSteps && surface < rayHeight) {
        previousRayHeight = rayHeight;
        previousSurface = surface;
        rayHeight -= stepHeight;
        uv -= delta;
        surface = textureGrad(normalBumpMap, uv, dx, dy).a;
        ++i;
    }

    // Ray and surface heights are linear in between: solve for where they cross.
    float above = previousRayHeight - previousSurface;     // >= 0
    float below = rayHeight - surface;                     // <= 0 at a hit
    float denominator = above - below;
    float t = denominator != 0.0 ? above / denominator : 0.0;   // 0 = previous sample, 1 = this one
    vec2 hitUV = uv + delta * (1.0 - t);

#ifdef SMCHECK_HIT_OUTPUT
    fragColor = vec4(hitUV, mix(previousRayHeight, rayHeight, t), 1.0);   // smcheck bench: the hit, not a colour
#else
    vec3 N = normalize(textureGrad(normalBumpMap, hitUV, dx, dy).rgb * 2.0 - 1.0);
    vec4 albedo = textureGrad(colorMap, hitUV, dx, dy);
    float diffuse = max(dot(N, normalize(tsL)), 0.0);
    fragColor = vec4(albedo.rgb * (ambient + lightColor * diffuse), albedo.a);
#endif
}
