// A batch of textures in a sampler array, each element read with a constant index (pixi.js batch).
#version 330

uniform sampler2D layers[3];
uniform float weights[3];

in vec2 uv;
out vec4 color;

void main()
{
    color = texture(layers[0], uv) * weights[0]
          + texture(layers[1], uv) * weights[1]
          + texture(layers[2], uv * 2.0) * weights[2];
}
