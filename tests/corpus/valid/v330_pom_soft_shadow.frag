// Parallax occlusion mapping with Tatarchuk's approximate soft shadows (7 height probes
// towards the light with growing weights), GLSL 3.30 core.
#version 330

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform int minSamples;
uniform int maxSamples;
uniform float shadowSoftening;

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;

layout(location = 0) out vec4 fragColor;

const float SHADOW_FRACTIONS[7] = float[7](0.88, 0.77, 0.66, 0.55, 0.44, 0.33, 0.22);
const float SHADOW_WEIGHTS[7] = float[7](1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0);

vec2 parallaxOcclusion(vec3 V, vec2 dx, vec2 dy, out float hitHeight)
{
    int n = int(mix(float(maxSamples), float(minSamples), V.z));
    float stepHeight = 1.0 / float(n);
    vec2 delta = V.xy * bumpScale * stepHeight / V.z;
    float ray = 1.0, lastRay = 1.0;
    float surface = textureGrad(normalBumpMap, texCoord, dx, dy).a;
    float lastSurface = surface;
    vec2 uv = texCoord;
    int i = 0;
    while (i < n && surface < ray) {
        lastRay = ray;
        lastSurface = surface;
        ray -= stepHeight;
        uv -= delta;
        surface = textureGrad(normalBumpMap, uv, dx, dy).a;
        i++;
    }
    float above = lastRay - lastSurface;
    float below = ray - surface;
    float t = (above - below) != 0.0 ? above / (above - below) : 0.0;
    hitHeight = mix(lastRay, ray, t);
    return uv + delta * (1.0 - t);
}

// 1 = fully lit; probes the height field along the light direction above the hit.
float softShadow(vec2 uv, float height, vec3 L, vec2 dx, vec2 dy)
{
    vec2 lightOffset = L.xy * bumpScale / L.z;
    float occlusion = 0.0;
    for (int k = 0; k < 7; ++k) {
        float f = SHADOW_FRACTIONS[k];
        float probe = textureGrad(normalBumpMap, uv + lightOffset * (1.0 - f) * (1.0 - height), dx, dy).a;
        float rayHeight = height + (1.0 - height) * (1.0 - f);
        occlusion = max(occlusion, (probe - rayHeight) * SHADOW_WEIGHTS[k]);
    }
    return 1.0 - clamp(occlusion * shadowSoftening, 0.0, 1.0);
}

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    vec2 dx = dFdx(texCoord);
    vec2 dy = dFdy(texCoord);
    float hitHeight;
    vec2 uv = parallaxOcclusion(V, dx, dy, hitHeight);
    vec3 N = normalize(textureGrad(normalBumpMap, uv, dx, dy).rgb * 2.0 - 1.0);
    float diffuse = max(dot(N, L), 0.0);
    float shadow = diffuse > 0.0 ? softShadow(uv, hitHeight, L, dx, dy) * 0.6 + 0.4 : 1.0;
    vec3 albedo = textureGrad(colorMap, uv, dx, dy).rgb;
    fragColor = vec4(albedo * (ambient + lightColor * diffuse * shadow), 1.0);
}
