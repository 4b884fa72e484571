// source: glumpy@1.2.1 glumpy/library/markers/marker-sdf.frag
// license: BSD-3-Clause
// verbatim: lines 10-52, lines 54-104, lines 106-110, lines 113-113, lines 116-138, lines 140-144, lines 149-149, lines 154-154, lines 159-159, lines 164-192, lines 194-198, lines 205-205, lines 212-212, lines 219-219, lines 226-226, lines 233-233, lines 240-274, lines 276-280, lines 289-289, lines 298-298, lines 307-307, lines 316-316, lines 325-325, lines 334-334, lines 343-343, lines 352-354, lines 357-357, lines 360-360, lines 363-363, lines 366-366, lines 369-369, lines 372-372, lines 375-375, lines 378-378, lines 381-381, lines 384-384, lines 387-387, lines 390-390, lines 393-393, lines 396-396, lines 399-399, lines 402-402
// SDF point marker: rotated point sprite, bicubic distance lookup, stroke/fill/exterior antialiasing.
// wrapper: #version 120 (glumpy's default GLSL version); misc/spatial-filters.frag (which marker-sdf.frag only declares) appended after it, with `texture` renamed u_tex
// the file's own #version 120 line moved into the wrapper
// gl_PointCoord replaced by the varying v_point_coord, the texture coordinate a D3D9 point sprite gets (spirv-cross has no HLSL form of gl_PointCoord); that line is not verbatim
#version 120
varying vec2 v_point_coord;
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

// Constants
// ------------------------------------
const float SQRT_2 = 1.4142135623730951;

// Uniforms
// ------------------------------------
uniform sampler2D u_texture;
uniform vec2 u_texture_shape;

// Varyings
// ------------------------------------
varying float v_antialias;
varying float v_linewidth;
varying vec4  v_fg_color;
varying vec4  v_bg_color;
varying float v_size;
varying vec2  v_rotation;

vec4 Nearest(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Bilinear(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Hanning(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Hamming(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Hermite(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Kaiser(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Quadric(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Bicubic(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 CatRom(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Mitchell(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Spline16(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Spline36(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Gaussian(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Bessel(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Sinc(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Lanczos(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);
vec4 Blackman(sampler2D u_data, vec2 u_shape, vec2 v_texcoord);

void main()
{
    vec2 P = v_point_coord.xy - vec2(0.5,0.5);
    P = vec2(v_rotation.x*P.x - v_rotation.y*P.y,
             v_rotation.y*P.x + v_rotation.x*P.y);
    P += vec2(0.5,0.5);

    float r = v_size + 2*(v_linewidth + 1.5*v_antialias);
    // float signed_distance = r * (texture2D(u_texture, P).r - 0.5);
    float signed_distance = r * (Bicubic(u_texture, u_texture_shape, P).r - 0.5);
    float t = v_linewidth/2.0 - v_antialias;
    float border_distance = abs(signed_distance) - t;
    float alpha = border_distance/v_antialias;
    alpha = exp(-alpha*alpha);


    // Within linestroke
    if( border_distance < 0 )
        gl_FragColor = v_fg_color;
    else if( signed_distance < 0 )
        // Inside shape
        if( border_distance > (v_linewidth/2.0 + v_antialias) )
            gl_FragColor = v_bg_color;
        else // Line stroke interior border
            gl_FragColor = mix(v_bg_color,v_fg_color,alpha);
    else
        // Outide shape
        if( border_distance > (v_linewidth/2.0 + v_antialias) )
            discard;
        else // Line stroke exterior border
            gl_FragColor = vec4(v_fg_color.rgb, v_fg_color.a * alpha);
}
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
