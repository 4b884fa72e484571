// texture2D is not in the 3.30 core profile.
// glslang: skip glslangValidator still offers the deprecated texture2D in a 3.30 core shader; the GLSL 3.30 spec lists it for the compatibility profile only, and Mesa's core profile rejects it
// E: 12:17 texture2D
#version 330 core

uniform sampler2D colorMap;
in vec2 texCoord;
layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = texture2D(colorMap, texCoord);
}
