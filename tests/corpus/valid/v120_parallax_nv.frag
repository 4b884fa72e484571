// Offset-limited parallax with the offset scaled by N.V (McGuire's variant of Welsh 2004).
#version 120

uniform sampler2D normalBumpMap;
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
    float h = texture2D(normalBumpMap, texCoord).a;
    vec2 uv = texCoord + (h - 0.5) * bumpScale * V.xy * V.z;
    vec3 N = normalize(texture2D(normalBumpMap, uv).xyz * 2.0 - 1.0);
    float diffuse = clamp(dot(N, normalize(tsL)), 0.0, 1.0);
    gl_FragColor = texture2D(colorMap, uv) * vec4(vec3(ambient) + lightColor * diffuse, 1.0);
}
