// One-pass fur: march the strand heights in furMap from the tips down (McGuire 2005 style),
// with a Kajiya-Kay-like highlight along the strand direction, GLSL 3.30.
#version 330

uniform sampler2D furMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;

layout(location = 0) out vec4 fragColor;

struct FurHit {
    vec2 uv;
    float height;
    vec4 strand;
};

FurHit marchFur(vec3 V)
{
    float numSteps = floor(mix(60.0, 10.0, V.z));
    float layer = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);
    FurHit hit = FurHit(texCoord, 1.0, textureLod(furMap, texCoord, 0.0));
    while (hit.strand.a < hit.height && hit.height > 0.0) {
        hit.height -= layer;
        hit.uv -= delta;
        hit.strand = textureLod(furMap, hit.uv, 0.0);
    }
    return hit;
}

void main()
{
    vec3 V = normalize(tsE);
    vec3 L = normalize(tsL);
    FurHit hit = marchFur(V);
    vec3 strandDir = vec3(0.0, 0.0, 1.0);
    float TdotH = dot(strandDir, normalize(L + V));
    float highlight = pow(sqrt(max(1.0 - TdotH * TdotH, 0.0)), 48.0);
    vec3 base = textureLod(colorMap, hit.uv, 0.0).rgb * hit.strand.rgb;
    float occlusion = mix(0.25, 1.0, hit.height);
    fragColor = vec4((base * (ambient + lightColor * max(L.z, 0.0)) + lightColor * highlight * 0.2) * occlusion, 1.0);
}
