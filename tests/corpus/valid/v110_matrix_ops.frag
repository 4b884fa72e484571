// Colour grading with matrices: a 3x3 colour matrix, a 4x4 affine transform and a manual transpose.
#version 110

uniform sampler2D colorMap;
uniform mat3 colorMatrix;
uniform mat4 uvTransform;
uniform float saturation;

varying vec2 texCoord;

mat3 transposed(mat3 m)
{
    return mat3(m[0][0], m[1][0], m[2][0],
                m[0][1], m[1][1], m[2][1],
                m[0][2], m[1][2], m[2][2]);
}

void main()
{
    vec2 uv = (uvTransform * vec4(texCoord, 0.0, 1.0)).xy;
    vec3 color = texture2D(colorMap, uv).rgb;
    color = transposed(colorMatrix) * color;
    float luma = dot(color, vec3(0.2126, 0.7152, 0.0722));
    color = mix(vec3(luma), color, saturation);
    mat2 swirl = mat2(0.8, -0.6, 0.6, 0.8);
    vec2 tint = swirl * color.rg;
    gl_FragColor = vec4(tint, color.b, 1.0);
}
