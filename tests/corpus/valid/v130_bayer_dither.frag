// Ordered dithering with a 4x4 Bayer matrix: integer and bitwise operations (GLSL 1.30).
#version 130

uniform sampler2D colorMap;
uniform float levels;

in vec2 texCoord;
out vec4 fragColor;

const int BAYER[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

float threshold(ivec2 pixel)
{
    int index = (pixel.x & 3) | ((pixel.y & 3) << 2);
    return (float(BAYER[index]) + 0.5) / 16.0;
}

void main()
{
    vec3 color = texture(colorMap, texCoord).rgb;
    float t = threshold(ivec2(gl_FragCoord.xy));
    vec3 quantised = floor(color * levels + t) / levels;
    fragColor = vec4(quantised, 1.0);
}
