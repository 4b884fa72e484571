// G-buffer fill for deferred shading: three render targets through gl_FragData (GLSL 1.10).
#version 110

uniform sampler2D colorMap;
uniform sampler2D normalBumpMap;
uniform float specularPower;

varying vec2 texCoord;
varying vec3 worldPosition;
varying vec3 worldNormal;
varying vec3 tangent;
varying vec3 bitangent;

vec3 encodeNormal(vec3 n)
{
    return n * 0.5 + 0.5;
}

void main()
{
    vec3 tsN = texture2D(normalBumpMap, texCoord).rgb * 2.0 - 1.0;
    mat3 tbn = mat3(normalize(tangent), normalize(bitangent), normalize(worldNormal));
    vec3 N = normalize(tbn * tsN);
    gl_FragData[0] = texture2D(colorMap, texCoord);
    gl_FragData[1] = vec4(encodeNormal(N), specularPower / 255.0);
    gl_FragData[2] = vec4(worldPosition, 1.0);
}
