// Deferred G-buffer with three explicit output locations, normal mapping in view space, GLSL 3.30.
#version 330

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform mat3 normalMatrix;
uniform float roughness;

in vec2 texCoord;
in vec3 worldNormal;
in vec3 tangent;
in vec3 bitangent;
in vec3 worldPosition;

layout(location = 0) out vec4 albedoOut;
layout(location = 1) out vec4 normalOut;
layout(location = 2) out vec4 positionOut;

vec2 octahedralEncode(vec3 n)
{
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0)
        e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e * 0.5 + 0.5;
}

void main()
{
    vec3 tsN = texture(normalBumpMap, texCoord).rgb * 2.0 - 1.0;
    mat3 tbn = mat3(normalize(tangent), normalize(bitangent), normalize(worldNormal));
    vec3 N = normalize(normalMatrix * (tbn * tsN));
    albedoOut = texture(colorMap, texCoord);
    normalOut = vec4(octahedralEncode(N), roughness, 0.0);
    positionOut = vec4(worldPosition, 1.0);
}
