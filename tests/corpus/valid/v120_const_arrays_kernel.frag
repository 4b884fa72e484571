// 5-tap Gaussian blur with constant weight and offset arrays (array constructors, GLSL 1.20).
#version 120

uniform sampler2D colorMap;
uniform vec2 texelSize;
uniform vec2 direction;          // (1, 0) or (0, 1)

varying vec2 texCoord;

const float WEIGHTS[3] = float[3](0.2270270270, 0.3162162162, 0.0702702703);
const float OFFSETS[3] = float[3](0.0, 1.3846153846, 3.2307692308);

void main()
{
    vec4 sum = texture2D(colorMap, texCoord) * WEIGHTS[0];
    for (int i = 1; i < 3; ++i) {
        vec2 offset = direction * texelSize * OFFSETS[i];
        sum += texture2D(colorMap, texCoord + offset) * WEIGHTS[i];
        sum += texture2D(colorMap, texCoord - offset) * WEIGHTS[i];
    }
    gl_FragColor = sum;
}
