// texture2DLod in a 1.20 fragment shader without GL_ARB_shader_texture_lod.
// E: 10:20 GL_ARB_shader_texture_lod
#version 120

uniform sampler2D normalBumpMap;
varying vec2 texCoord;

void main()
{
    float height = texture2DLod(normalBumpMap, texCoord, 0.0).a;
    gl_FragColor = vec4(height);
}
