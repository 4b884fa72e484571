// gl_FragColor is not in the 3.30 core profile.
// glslang: skip glslangValidator still declares gl_FragColor in a 3.30 core shader; the GLSL 3.30 spec makes it a compatibility-profile built-in only, and Mesa's core profile rejects it
// E: 11:5 gl_FragColor
#version 330 core

uniform sampler2D colorMap;
in vec2 texCoord;

void main()
{
    gl_FragColor = texture(colorMap, texCoord);
}
