// Fur as a steep-parallax march through a strand height texture (furMap.a), GLSL 1.20.
#version 120
#extension GL_ARB_shader_texture_lod : require

uniform sampler2D furMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

void main()
{
    vec3 V = normalize(tsE);
    float numSteps = floor(mix(48.0, 8.0, V.z));
    float layer = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);
    vec2 uv = texCoord;
    float height = 1.0;
    vec4 strand = texture2DLod(furMap, uv, 0.0);
    int steps = 0;
    while (strand.a < height && steps < int(numSteps)) {
        height -= layer;
        uv -= delta;
        strand = texture2DLod(furMap, uv, 0.0);
        steps++;
    }
    float occlusion = mix(0.3, 1.0, height);
    vec3 base = texture2DLod(colorMap, uv, 0.0).rgb;
    float light = ambient + max(normalize(tsL).z, 0.0);
    gl_FragColor = vec4(base * strand.rgb * occlusion * lightColor * light, 1.0);
}
