// Normal mapping, GLSL ES 1.00 (WebGL 1 style): tangent-space normal map + diffuse + specular.
#version 100
precision mediump float;

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform vec3 lightColor;
uniform float ambient;

varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;

#define SHININESS 32.0

void main()
{
    vec3 N = normalize(texture2D(normalBumpMap, texCoord).rgb * 2.0 - 1.0);
    vec3 L = normalize(tsL);
    vec3 V = normalize(tsE);
    vec3 H = normalize(L + V);
    vec4 albedo = texture2D(colorMap, texCoord);
    float diffuse = max(dot(N, L), 0.0);
    float specular = pow(max(dot(N, H), 0.0), SHININESS);
    gl_FragColor = vec4(albedo.rgb * (ambient + lightColor * diffuse) + lightColor * specular, albedo.a);
}
