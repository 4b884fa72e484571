// source: glumpy@1.2.1 glumpy/library/misc/spatial-filters.frag
// license: BSD-3-Clause
// verbatim: lines 8-29, lines 31-35, lines 38-38, lines 41-63, lines 65-69, lines 74-74, lines 79-79, lines 84-84, lines 89-117, lines 119-123, lines 130-130, lines 137-137, lines 144-144, lines 151-151, lines 158-158, lines 165-199, lines 201-205, lines 214-214, lines 223-223, lines 232-232, lines 241-241, lines 250-250, lines 259-259, lines 268-268, lines 277-279, lines 282-282, lines 285-285, lines 288-288, lines 291-291, lines 294-294, lines 297-297, lines 300-300, lines 303-303, lines 306-306, lines 309-309, lines 312-312, lines 315-315, lines 318-318, lines 321-321, lines 324-324, lines 327-327
// spatial-filters.frag: Lanczos interpolation, 6x6 texel taps weighted by a kernel texture (generated filter library).
// wrapper: #version 120 (glumpy's default GLSL version)
// identifier `texture` (a parameter name) renamed u_tex: it is a built-in function from GLSL 1.30 on, and the reference route upgrades the shader to 4.50 (those lines are not verbatim)
#version 120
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
uniform sampler2D u_data;
uniform vec2 u_shape;
varying vec2 v_texcoord;
void main()
{
    gl_FragColor = Lanczos(u_data, u_shape, v_texcoord);
}
