#version 330
// Parallax occlusion mapping (Tatarchuk 2006) with explicit gradients.
uniform sampler2D heightMap;
uniform sampler2D albedoMap;
uniform float heightScale;
uniform int minSamples = 8;
uniform int maxSamples = 32;


in vec2 uv;
in vec3 tsView;
in vec3 tsNormal;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 V = normalize(tsView);
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    int samples = int(mix(float(maxSamples), float(minSamples), dot(V, normalize(tsNormal))));
    float stepSize = 1.0 / float(samples);
    vec2 maxOffset = -V.xy / V.z * heightScale;
    float rayHeight = 1.0, prevRay = 1.0, surf = 1.0, prevSurf = 1.0;
    vec2 offset = vec2(0.0);
    for (int k = 0; k < samples; ++k) {
        surf = textureGrad(heightMap, uv + offset, dx, dy).r;
        if (surf > rayHeight) break;
        prevRay = rayHeight; prevSurf = surf;
        rayHeight -= stepSize;
        offset += maxOffset * stepSize;
    }
    float d0 = prevRay - prevSurf, d1 = rayHeight - surf;
    float t = d0 / (d0 - d1 + 1e-6);
    vec2 hit = uv + offset - maxOffset * stepSize * (1.0 - t);
    outColor = vec4(textureGrad(albedoMap, hit, dx, dy).rgb, 1u > 0u ? 1.0 : 0.0);
}
