// Toon shading with a switch on an integer band and a textured outline term, GLSL 1.30.
#version 130

uniform sampler2D colorMap;
uniform vec3 lightColor;
uniform float outlineWidth;

in vec2 texCoord;
in vec3 worldNormal;
in vec3 worldPosition;
in vec3 eyePosition;

out vec4 fragColor;

float bandShade(int band)
{
    float shade;
    switch (band) {
    case 0:
        shade = 0.2;
        break;
    case 1:
        shade = 0.5;
        break;
    case 2:
        shade = 0.8;
        break;
    default:
        shade = 1.0;
        break;
    }
    return shade;
}

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(vec3(0.4, 0.8, 0.2));
    vec3 V = normalize(eyePosition - worldPosition);
    int band = clamp(int(max(dot(N, L), 0.0) * 4.0), 0, 3);
    float outline = step(outlineWidth, abs(dot(N, V)));
    vec3 albedo = texture(colorMap, texCoord).rgb;
    fragColor = vec4(albedo * lightColor * bandShade(band) * outline, 1.0);
}
