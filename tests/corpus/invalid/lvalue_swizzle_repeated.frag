// l-value swizzle naming a component twice.
// E: 10:8 duplicate
#version 110

varying vec2 texCoord;

void main()
{
    vec2 uv = texCoord;
    uv.xx = vec2(0.5, 0.25);
    gl_FragColor = vec4(uv, 0.0, 1.0);
}
