// A 4-tap blur whose coordinates come precomputed in a varying array (pixi.js's blur passes,
// three's SMAA offsets), and a tangent frame passed as a mat3 varying.
#version 330

uniform sampler2D colorMap;
uniform sampler2D normalMap;
uniform vec3 lightDir;

in vec2 blurCoords[4];
in mat3 tangentFrame;
out vec4 color;

void main()
{
    vec4 sum = texture(colorMap, blurCoords[0]) * 0.2;
    sum += texture(colorMap, blurCoords[1]) * 0.3;
    sum += texture(colorMap, blurCoords[2]) * 0.3;
    sum += texture(colorMap, blurCoords[3]) * 0.2;
    vec3 n = normalize(tangentFrame * (texture(normalMap, blurCoords[2]).xyz * 2.0 - 1.0));
    color = vec4(sum.rgb * max(dot(n, lightDir), 0.0), sum.a);
}
