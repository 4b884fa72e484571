// Steep parallax with self-shadowing and corrected depth (McGuire 2005), GLSL 3.30.
#version 330

uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
uniform vec3 lightColor;
uniform float ambient;
uniform float worldUnitsPerUV;
uniform float nearPlane;
uniform float farPlane;

in vec2 texCoord;
in vec3 tsE;
in vec3 tsL;
in float eyeDepth;

layout(location = 0) out vec4 fragColor;

float marchDown(vec3 V, inout vec2 uv, out vec4 nb)
{
    float numSteps = floor(mix(60.0, 10.0, V.z));
    float stepHeight = 1.0 / numSteps;
    vec2 delta = V.xy * bumpScale / (V.z * numSteps);
    float height = 1.0;
    nb = textureLod(normalBumpMap, uv, 0.0);
    while (nb.a < height) {
        height -= stepHeight;
        uv -= delta;
        nb = textureLod(normalBumpMap, uv, 0.0);
    }
    return height;
}

void main()
{
    vec3 V = normalize(tsE);
    vec2 uv = texCoord;
    vec4 nb;
    float height = marchDown(V, uv, nb);
    float rayDistance = (1.0 - height) * bumpScale * worldUnitsPerUV / V.z;
    float z = eyeDepth + rayDistance * eyeDepth / length(tsE);
    // McGuire: depth ~ 1/z; affine map to [0,1] for the standard perspective projection
    gl_FragDepth = (farPlane / (farPlane - nearPlane)) * (1.0 - nearPlane / z);
    vec3 N = normalize(nb.rgb * 2.0 - 1.0);
    vec3 albedo = textureLod(colorMap, uv, 0.0).rgb;
    fragColor = vec4(albedo * (ambient + lightColor * max(dot(N, normalize(tsL)), 0.0)), 1.0);
}
