// if on a float.
// E: 11:9 bool
#version 110

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    float height = texture2D(normalBumpMap, texCoord).a;
    if (height)
        discard;
    gl_FragColor = vec4(height);
}
