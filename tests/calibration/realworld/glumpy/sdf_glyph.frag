// source: glumpy@1.2.1 glumpy/library/collections/sdf-glyph.frag
// license: BSD-3-Clause
// verbatim: lines 11-93, lines 95-99, lines 102-102, lines 105-127, lines 129-133, lines 138-138, lines 143-143, lines 148-148, lines 153-181, lines 183-187, lines 194-194, lines 201-201, lines 208-208, lines 215-215, lines 222-222, lines 229-263, lines 265-269, lines 278-278, lines 287-287, lines 296-296, lines 305-305, lines 314-314, lines 323-323, lines 332-332, lines 341-343, lines 346-346, lines 349-349, lines 352-352, lines 355-355, lines 358-358, lines 361-361, lines 364-364, lines 367-367, lines 370-370, lines 373-373, lines 376-376, lines 379-379, lines 382-382, lines 385-385, lines 388-388, lines 391-391, lines 394-410, lines 412-412, lines 414-423, lines 425-452, lines 457-463
// signed-distance-field glyph (text) rendering: bicubic SDF lookup when magnified, fwidth antialiasing, 4-tap supersampling when small.
// wrapper: #version 120 (glumpy's default GLSL version)
// #include "..." files inlined verbatim once each, as glumpy's preprocessor resolves them from glumpy/library/: math/constants.glsl, misc/spatial-filters.frag
// lines starting with <viewport.clipping> removed (unattached glumpy hooks)
// identifier `texture` (a parameter name) renamed u_tex: it is a built-in function from GLSL 1.30 on, and the reference route upgrades the shader to 4.50 (those lines are not verbatim)
// function `sample` renamed sdf_sample: `sample` is a keyword from GLSL 4.00 on (those lines are not verbatim)
#version 120
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------
// Ref: http://www.java-gaming.org/index.php?topic=33612.0
//      http://www.reddit.com/
//       -> r/gamedev/comments/2879jd/just_found_out_about_signed_distance_field_text/
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

#ifndef _GLUMPY__CONSTANTS__
#define _GLUMPY__CONSTANTS__

// The base of natural logarithms (e)
const float M_E = 2.71828182845904523536028747135266250;

// The logarithm to base 2 of M_E (log2(e))
const float M_LOG2E = 1.44269504088896340735992468100189214;

// The logarithm to base 10 of M_E (log10(e))
const float M_LOG10E = 0.434294481903251827651128918916605082;

// The natural logarithm of 2 (loge(2))
const float M_LN2 = 0.693147180559945309417232121458176568;

// The natural logarithm of 10 (loge(10))
const float M_LN10 = 2.30258509299404568401799145468436421;

// Pi, the ratio of a circle's circumference to its diameter.
const float M_PI = 3.14159265358979323846264338327950288;

// Pi divided by two (pi/2)
const float M_PI_2 = 1.57079632679489661923132169163975144;

// Pi divided by four  (pi/4)
const float M_PI_4 = 0.785398163397448309615660845819875721;

// The reciprocal of pi (1/pi)
const float M_1_PI = 0.318309886183790671537767526745028724;

// Two times the reciprocal of pi (2/pi)
const float M_2_PI = 0.636619772367581343075535053490057448;

// Two times the reciprocal of the square root of pi (2/sqrt(pi))
const float M_2_SQRTPI = 1.12837916709551257389615890312154517;

// The square root of two (sqrt(2))
const float M_SQRT2 = 1.41421356237309504880168872420969808;

// The reciprocal of the square root of two (1/sqrt(2))
const float M_SQRT1_2 = 0.707106781186547524400844362104849039;

// 1 degree in radians
const float degree = 180.0/M_PI;

// 1 radian in degrees
const float radian = M_PI/180.0;

#endif
// ------------------------------------
// Automatically generated, do not edit
// ------------------------------------

const float kernel_bias  = -0.234377;
const float kernel_scale = 1.241974;
uniform sampler2D u_kernel;

vec4
filter1D_radius1( sampler2D kernel, float index, float x, vec4 c0, vec4 c1 )
{
    float w, w_sum = 0.0;
    vec4 r = vec4(0.0,0.0,0.0,0.0);
    w = texture2D(kernel, vec2(0.000000+(x/1.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c0 * w;
    w = texture2D(kernel, vec2(1.000000-(x/1.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c1 * w;
    return r;
}
vec4
filter2D_radius1(sampler2D u_tex, sampler2D kernel, float index, vec2 uv, vec2 pixel )
{
    vec2 texel = uv/pixel - vec2(0.5,0.5) ;
    vec2 f = fract(texel);
    texel = (texel-fract(texel)+vec2(0.001,0.001))*pixel;
    vec4 t0 = filter1D_radius1(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(0,0)*pixel),
        texture2D( u_tex, texel + vec2(1,0)*pixel));
    vec4 t1 = filter1D_radius1(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(0,1)*pixel),
        texture2D( u_tex, texel + vec2(1,1)*pixel));
    return filter1D_radius1(kernel, index, f.y, t0, t1);
}

vec4
filter1D_radius2( sampler2D kernel, float index, float x, vec4 c0, vec4 c1, vec4 c2, vec4 c3 )
{
    float w, w_sum = 0.0;
    vec4 r = vec4(0.0,0.0,0.0,0.0);
    w = texture2D(kernel, vec2(0.500000+(x/2.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c0 * w;
    w = texture2D(kernel, vec2(0.500000-(x/2.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c2 * w;
    w = texture2D(kernel, vec2(0.000000+(x/2.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c1 * w;
    w = texture2D(kernel, vec2(1.000000-(x/2.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c3 * w;
    return r;
}
vec4
filter2D_radius2(sampler2D u_tex, sampler2D kernel, float index, vec2 uv, vec2 pixel )
{
    vec2 texel = uv/pixel - vec2(0.5,0.5) ;
    vec2 f = fract(texel);
    texel = (texel-fract(texel)+vec2(0.001,0.001))*pixel;
    vec4 t0 = filter1D_radius2(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-1,-1)*pixel),
        texture2D( u_tex, texel + vec2(0,-1)*pixel),
        texture2D( u_tex, texel + vec2(1,-1)*pixel),
        texture2D( u_tex, texel + vec2(2,-1)*pixel));
    vec4 t1 = filter1D_radius2(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-1,0)*pixel),
        texture2D( u_tex, texel + vec2(0,0)*pixel),
        texture2D( u_tex, texel + vec2(1,0)*pixel),
        texture2D( u_tex, texel + vec2(2,0)*pixel));
    vec4 t2 = filter1D_radius2(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-1,1)*pixel),
        texture2D( u_tex, texel + vec2(0,1)*pixel),
        texture2D( u_tex, texel + vec2(1,1)*pixel),
        texture2D( u_tex, texel + vec2(2,1)*pixel));
    vec4 t3 = filter1D_radius2(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-1,2)*pixel),
        texture2D( u_tex, texel + vec2(0,2)*pixel),
        texture2D( u_tex, texel + vec2(1,2)*pixel),
        texture2D( u_tex, texel + vec2(2,2)*pixel));
    return filter1D_radius2(kernel, index, f.y, t0, t1, t2, t3);
}

vec4
filter1D_radius3( sampler2D kernel, float index, float x, vec4 c0, vec4 c1, vec4 c2, vec4 c3, vec4 c4, vec4 c5 )
{
    float w, w_sum = 0.0;
    vec4 r = vec4(0.0,0.0,0.0,0.0);
    w = texture2D(kernel, vec2(0.666667+(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c0 * w;
    w = texture2D(kernel, vec2(0.333333-(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c3 * w;
    w = texture2D(kernel, vec2(0.333333+(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c1 * w;
    w = texture2D(kernel, vec2(0.666667-(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c4 * w;
    w = texture2D(kernel, vec2(0.000000+(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c2 * w;
    w = texture2D(kernel, vec2(1.000000-(x/3.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c5 * w;
    return r;
}
vec4
filter2D_radius3(sampler2D u_tex, sampler2D kernel, float index, vec2 uv, vec2 pixel )
{
    vec2 texel = uv/pixel - vec2(0.5,0.5) ;
    vec2 f = fract(texel);
    texel = (texel-fract(texel)+vec2(0.001,0.001))*pixel;
    vec4 t0 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,-2)*pixel),
        texture2D( u_tex, texel + vec2(-1,-2)*pixel),
        texture2D( u_tex, texel + vec2(0,-2)*pixel),
        texture2D( u_tex, texel + vec2(1,-2)*pixel),
        texture2D( u_tex, texel + vec2(2,-2)*pixel),
        texture2D( u_tex, texel + vec2(3,-2)*pixel));
    vec4 t1 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,-1)*pixel),
        texture2D( u_tex, texel + vec2(-1,-1)*pixel),
        texture2D( u_tex, texel + vec2(0,-1)*pixel),
        texture2D( u_tex, texel + vec2(1,-1)*pixel),
        texture2D( u_tex, texel + vec2(2,-1)*pixel),
        texture2D( u_tex, texel + vec2(3,-1)*pixel));
    vec4 t2 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,0)*pixel),
        texture2D( u_tex, texel + vec2(-1,0)*pixel),
        texture2D( u_tex, texel + vec2(0,0)*pixel),
        texture2D( u_tex, texel + vec2(1,0)*pixel),
        texture2D( u_tex, texel + vec2(2,0)*pixel),
        texture2D( u_tex, texel + vec2(3,0)*pixel));
    vec4 t3 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,1)*pixel),
        texture2D( u_tex, texel + vec2(-1,1)*pixel),
        texture2D( u_tex, texel + vec2(0,1)*pixel),
        texture2D( u_tex, texel + vec2(1,1)*pixel),
        texture2D( u_tex, texel + vec2(2,1)*pixel),
        texture2D( u_tex, texel + vec2(3,1)*pixel));
    vec4 t4 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,2)*pixel),
        texture2D( u_tex, texel + vec2(-1,2)*pixel),
        texture2D( u_tex, texel + vec2(0,2)*pixel),
        texture2D( u_tex, texel + vec2(1,2)*pixel),
        texture2D( u_tex, texel + vec2(2,2)*pixel),
        texture2D( u_tex, texel + vec2(3,2)*pixel));
    vec4 t5 = filter1D_radius3(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-2,3)*pixel),
        texture2D( u_tex, texel + vec2(-1,3)*pixel),
        texture2D( u_tex, texel + vec2(0,3)*pixel),
        texture2D( u_tex, texel + vec2(1,3)*pixel),
        texture2D( u_tex, texel + vec2(2,3)*pixel),
        texture2D( u_tex, texel + vec2(3,3)*pixel));
    return filter1D_radius3(kernel, index, f.y, t0, t1, t2, t3, t4, t5);
}

vec4
filter1D_radius4( sampler2D kernel, float index, float x, vec4 c0, vec4 c1, vec4 c2, vec4 c3, vec4 c4, vec4 c5, vec4 c6, vec4 c7 )
{
    float w, w_sum = 0.0;
    vec4 r = vec4(0.0,0.0,0.0,0.0);
    w = texture2D(kernel, vec2(0.750000+(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c0 * w;
    w = texture2D(kernel, vec2(0.250000-(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c4 * w;
    w = texture2D(kernel, vec2(0.500000+(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c1 * w;
    w = texture2D(kernel, vec2(0.500000-(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c5 * w;
    w = texture2D(kernel, vec2(0.250000+(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c2 * w;
    w = texture2D(kernel, vec2(0.750000-(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c6 * w;
    w = texture2D(kernel, vec2(0.000000+(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c3 * w;
    w = texture2D(kernel, vec2(1.000000-(x/4.0),index) ).r;
    w = w*kernel_scale + kernel_bias;
    r += c7 * w;
    return r;
}
vec4
filter2D_radius4(sampler2D u_tex, sampler2D kernel, float index, vec2 uv, vec2 pixel )
{
    vec2 texel = uv/pixel - vec2(0.5,0.5) ;
    vec2 f = fract(texel);
    texel = (texel-fract(texel)+vec2(0.001,0.001))*pixel;
    vec4 t0 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,-3)*pixel),
        texture2D( u_tex, texel + vec2(-2,-3)*pixel),
        texture2D( u_tex, texel + vec2(-1,-3)*pixel),
        texture2D( u_tex, texel + vec2(0,-3)*pixel),
        texture2D( u_tex, texel + vec2(1,-3)*pixel),
        texture2D( u_tex, texel + vec2(2,-3)*pixel),
        texture2D( u_tex, texel + vec2(3,-3)*pixel),
        texture2D( u_tex, texel + vec2(4,-3)*pixel));
    vec4 t1 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,-2)*pixel),
        texture2D( u_tex, texel + vec2(-2,-2)*pixel),
        texture2D( u_tex, texel + vec2(-1,-2)*pixel),
        texture2D( u_tex, texel + vec2(0,-2)*pixel),
        texture2D( u_tex, texel + vec2(1,-2)*pixel),
        texture2D( u_tex, texel + vec2(2,-2)*pixel),
        texture2D( u_tex, texel + vec2(3,-2)*pixel),
        texture2D( u_tex, texel + vec2(4,-2)*pixel));
    vec4 t2 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,-1)*pixel),
        texture2D( u_tex, texel + vec2(-2,-1)*pixel),
        texture2D( u_tex, texel + vec2(-1,-1)*pixel),
        texture2D( u_tex, texel + vec2(0,-1)*pixel),
        texture2D( u_tex, texel + vec2(1,-1)*pixel),
        texture2D( u_tex, texel + vec2(2,-1)*pixel),
        texture2D( u_tex, texel + vec2(3,-1)*pixel),
        texture2D( u_tex, texel + vec2(4,-1)*pixel));
    vec4 t3 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,0)*pixel),
        texture2D( u_tex, texel + vec2(-2,0)*pixel),
        texture2D( u_tex, texel + vec2(-1,0)*pixel),
        texture2D( u_tex, texel + vec2(0,0)*pixel),
        texture2D( u_tex, texel + vec2(1,0)*pixel),
        texture2D( u_tex, texel + vec2(2,0)*pixel),
        texture2D( u_tex, texel + vec2(3,0)*pixel),
        texture2D( u_tex, texel + vec2(4,0)*pixel));
    vec4 t4 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,1)*pixel),
        texture2D( u_tex, texel + vec2(-2,1)*pixel),
        texture2D( u_tex, texel + vec2(-1,1)*pixel),
        texture2D( u_tex, texel + vec2(0,1)*pixel),
        texture2D( u_tex, texel + vec2(1,1)*pixel),
        texture2D( u_tex, texel + vec2(2,1)*pixel),
        texture2D( u_tex, texel + vec2(3,1)*pixel),
        texture2D( u_tex, texel + vec2(4,1)*pixel));
    vec4 t5 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,2)*pixel),
        texture2D( u_tex, texel + vec2(-2,2)*pixel),
        texture2D( u_tex, texel + vec2(-1,2)*pixel),
        texture2D( u_tex, texel + vec2(0,2)*pixel),
        texture2D( u_tex, texel + vec2(1,2)*pixel),
        texture2D( u_tex, texel + vec2(2,2)*pixel),
        texture2D( u_tex, texel + vec2(3,2)*pixel),
        texture2D( u_tex, texel + vec2(4,2)*pixel));
    vec4 t6 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,3)*pixel),
        texture2D( u_tex, texel + vec2(-2,3)*pixel),
        texture2D( u_tex, texel + vec2(-1,3)*pixel),
        texture2D( u_tex, texel + vec2(0,3)*pixel),
        texture2D( u_tex, texel + vec2(1,3)*pixel),
        texture2D( u_tex, texel + vec2(2,3)*pixel),
        texture2D( u_tex, texel + vec2(3,3)*pixel),
        texture2D( u_tex, texel + vec2(4,3)*pixel));
    vec4 t7 = filter1D_radius4(kernel, index, f.x,
        texture2D( u_tex, texel + vec2(-3,4)*pixel),
        texture2D( u_tex, texel + vec2(-2,4)*pixel),
        texture2D( u_tex, texel + vec2(-1,4)*pixel),
        texture2D( u_tex, texel + vec2(0,4)*pixel),
        texture2D( u_tex, texel + vec2(1,4)*pixel),
        texture2D( u_tex, texel + vec2(2,4)*pixel),
        texture2D( u_tex, texel + vec2(3,4)*pixel),
        texture2D( u_tex, texel + vec2(4,4)*pixel));
    return filter1D_radius4(kernel, index, f.y, t0, t1, t2, t3, t4, t5, t6, t7);
}

vec4 Nearest(sampler2D u_tex, vec2 shape, vec2 uv)
{ return texture2D(u_tex,uv); }

vec4 Bilinear(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius1(u_tex, u_kernel, 0.031250, uv, 1.0/shape); }

vec4 Hanning(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius1(u_tex, u_kernel, 0.093750, uv, 1.0/shape); }

vec4 Hamming(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius1(u_tex, u_kernel, 0.156250, uv, 1.0/shape); }

vec4 Hermite(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius1(u_tex, u_kernel, 0.218750, uv, 1.0/shape); }

vec4 Kaiser(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius1(u_tex, u_kernel, 0.281250, uv, 1.0/shape); }

vec4 Quadric(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.343750, uv, 1.0/shape); }

vec4 Bicubic(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.406250, uv, 1.0/shape); }

vec4 CatRom(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.468750, uv, 1.0/shape); }

vec4 Mitchell(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.531250, uv, 1.0/shape); }

vec4 Spline16(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.593750, uv, 1.0/shape); }

vec4 Spline36(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius3(u_tex, u_kernel, 0.656250, uv, 1.0/shape); }

vec4 Gaussian(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius2(u_tex, u_kernel, 0.718750, uv, 1.0/shape); }

vec4 Bessel(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius4(u_tex, u_kernel, 0.781250, uv, 1.0/shape); }

vec4 Sinc(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius4(u_tex, u_kernel, 0.843750, uv, 1.0/shape); }

vec4 Lanczos(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius4(u_tex, u_kernel, 0.906250, uv, 1.0/shape); }

vec4 Blackman(sampler2D u_tex, vec2 shape, vec2 uv)
{ return filter2D_radius4(u_tex, u_kernel, 0.968750, uv, 1.0/shape); }

// Uniforms
// ------------------------------------
uniform sampler2D atlas_data;
uniform vec2      atlas_shape;

// Varyings
// ------------------------------------
varying float v_scale;
varying vec2 v_texcoord;
varying vec4 v_color;


float contour(in float d, in float w)
{
    return smoothstep(0.5 - w, 0.5 + w, d);
}
float sdf_sample(sampler2D u_tex, vec2 uv, float w)
{
    return contour(texture2D(u_tex, uv).r, w);
}


// Main
// ------------------------------------
void main(void)
{

    vec4 color = v_color;

    // Retrieve distance from u_tex
    float dist;
    if(v_scale > 50) {
        dist = Bicubic(atlas_data, atlas_shape, v_texcoord).r;
        // Debug
        // color = vec4(0,0,1,1);
    } else {
        dist = texture2D(atlas_data, v_texcoord).r;
    }


    // fwidth helps keep outlines a constant width irrespective of scaling
    // GLSL's fwidth = abs(dFdx(uv)) + abs(dFdy(uv))
    float width = fwidth(dist);

    // Regular SDF
    float alpha = contour( dist, width );

    // Supersampled version (when scale is small)
    if (v_scale < 30)
    {
        // Debug
        // color = vec4(1,0,0,1);

        // Supersample, 4 extra points
        // Half of 1/sqrt2; you can play with this
        float dscale = 0.5 * M_SQRT1_2;
        vec2 duv = dscale * (dFdx(v_texcoord) + dFdy(v_texcoord));
        vec4 box = vec4(v_texcoord-duv, v_texcoord+duv);
        float asum = sdf_sample(atlas_data, box.xy, width)
                   + sdf_sample(atlas_data, box.zw, width)
                   + sdf_sample(atlas_data, box.xw, width)
                   + sdf_sample(atlas_data, box.zy, width);

        // weighted average, with 4 extra points having 0.5 weight each,
        // so 1 + 0.5*4 = 3 is the divisor
        alpha = (alpha + 0.5 * asum) / 3.0;
    }
    gl_FragColor = vec4(color.rgb, alpha*color.a);
}
