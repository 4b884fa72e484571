#version 120
#extension GL_ARB_shader_texture_lod : require
// Steep parallax mapping (McGuire & McGuire 2005): a linear march of up to
// mix(60, 10, tsE.z) steps, self-shadowing and a corrected depth.
uniform sampler2D bumpMap;
uniform sampler2D colorMap;
uniform float bumpScale;
varying vec2 texCoord;
varying vec3 tsE;
varying vec3 tsL;
varying float eyeDepth;

float heightAt(vec2 p)
{
    return texture2D(bumpMap, p).a;
}

void main()
{
    vec3 E = normalize(tsE);
    float numSteps = mix(60.0, 10.0, E.z);
    float step = 1.0 / numSteps;
    vec2 delta = vec2(-E.x, E.y) * bumpScale / (E.z * numSteps);
    float h = 1.0;
    vec2 t = texCoord;
    float tex = heightAt(t);
    for (int i = 0; i < 60; ++i) {
        if (float(i) >= numSteps || tex >= h)
            break;
        h -= step;
        t += delta;
        tex = heightAt(t);
    }
    // Self-shadowing: march towards the light from the hit point.
    vec3 L = normalize(tsL);
    float shadow = 1.0;
    if (L.z > 0.0) {
        vec2 ld = L.xy * bumpScale / (L.z * numSteps);
        float hl = h + step * 0.1;
        vec2 tl = t;
        while (hl < 1.0 && shadow > 0.0) {
            hl += step;
            tl += ld;
            if (texture2DLod(bumpMap, tl, 0.0).a > hl) shadow = 0.3;
        }
    }
    gl_FragDepth = gl_FragCoord.z + (1.0 - h) * bumpScale / max(eyeDepth, 1e-3);
    gl_FragColor = vec4(texture2D(colorMap, t).rgb * shadow, 1.0);
}
