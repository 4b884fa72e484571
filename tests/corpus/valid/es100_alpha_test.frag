// Alpha-tested foliage with discard, GLSL ES 1.00.
#version 100
precision mediump float;

uniform sampler2D colorMap;
uniform float alphaCutoff;
uniform float ambient;
uniform vec3 lightColor;

varying vec2 texCoord;
varying vec3 tsL;

void main()
{
    vec4 albedo = texture2D(colorMap, texCoord);
    if (albedo.a < alphaCutoff)
        discard;
    // foliage: wrap lighting, light leaks through the leaf
    float wrap = clamp((tsL.z + 0.5) / 1.5, 0.0, 1.0);
    gl_FragColor = vec4(albedo.rgb * (ambient + lightColor * wrap), 1.0);
}
