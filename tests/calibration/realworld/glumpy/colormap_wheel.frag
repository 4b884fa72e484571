// source: glumpy@1.2.1 glumpy/library/colormaps/wheel.glsl
// license: BSD-3-Clause
// verbatim: lines 8-68
// colormap_wheel (colormap library) applied to a scalar field with under/over colours.
// wrapper: #version 120 (glumpy's default GLSL version)
// #include "..." files inlined verbatim once each, as glumpy's preprocessor resolves them from glumpy/library/: colormaps/util.glsl
#version 120
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

/*
 * t <= 0    : return 0
 * 0 < t < 1 : return t
 * t >= 1    : return 0
 */
float
colormap_segment(float edge0, float edge1, float x)
{
    return step(edge0,x) * (1.0-step(edge1,x));
}

/*
 * t <= 0    : return under
 * 0 < t < 1 : return color
 * t >= 1    : return over
 */
vec3
colormap_underover(float t, vec3 color, vec3 under, vec3 over)
{
    return step(t,0.0)*under +
           colormap_segment(0.0,1.0,t)*color +
           step(1.0,t)*over;
}

/*
 * t <= 0    : return under
 * 0 < t < 1 : return color
 * t >= 1    : return over
 */
vec4
colormap_underover(float t, vec4 color, vec4 under, vec4 over)
{
    return step(t,0.0)*under +
           colormap_segment(0.0,1.0,t)*color +
           step(1.0,t)*over;
}

// Wheel colormap by Morgan McGuire
vec3 colormap_wheel(float t)
{
    return clamp(abs(fract(t + vec3(1.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) -1.0, 0.0, 1.0);
}

vec3 colormap_wheel(float t, vec3 under, vec3 over)
{
    return colormap_underover(t, colormap_wheel(t), under, over);
}

vec4 colormap_wheel(float t, vec4 under, vec4 over)
{
    return colormap_underover(t, vec4(colormap_wheel(t),1.0), under, over);
}
uniform sampler2D u_data;
uniform vec4 u_under;
uniform vec4 u_over;
varying vec2 v_texcoord;
void main()
{
    float t = texture2D(u_data, v_texcoord).r;
    gl_FragColor = colormap_wheel(t, u_under, u_over);
}
