// the same local declared twice in one block.
// E: 11:11 redefinition
#version 110

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    float height = texture2D(normalBumpMap, texCoord).a;
    float height = 1.0 - height;
    gl_FragColor = vec4(height);
}
