#version 110
// Per-pixel normal mapping, one directional light, GLSL 1.10.
uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform vec3 lightColor;
varying vec2 texCoord;
varying vec3 tsLight;   // light direction in tangent space
varying vec3 tsEye;

vec3 unpackNormal(in vec4 texel)
{
    return normalize(texel.xyz * 2.0 - 1.0);
}

void main()
{
    vec3 N = unpackNormal(texture2D(normalMap, texCoord));
    vec3 L = normalize(tsLight);
    vec3 H = normalize(L + normalize(tsEye));
    float diffuse = max(dot(N, L), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), 32.0) : 0.0;
    vec4 base = texture2D(diffuseMap, texCoord);
    gl_FragColor = vec4(base.rgb * lightColor * diffuse + vec3(specular), base.a);
}
