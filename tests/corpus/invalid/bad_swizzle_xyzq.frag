// swizzle letter that does not exist.
// E: 11:26 swizzle
#version 110

uniform sampler2D colorMap;
varying vec2 texCoord;

void main()
{
    vec4 color = texture2D(colorMap, texCoord);
    gl_FragColor = color.xyzq;
}
