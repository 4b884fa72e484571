// source: glumpy@1.2.1 glumpy/library/collections/agg-point.frag
// license: BSD-3-Clause
// verbatim: lines 11-79, lines 81-84
// antialiased filled disc point.
// wrapper: #version 120 (glumpy's default GLSL version)
// #include "..." files inlined verbatim once each, as glumpy's preprocessor resolves them from glumpy/library/: markers/disc.glsl, antialias/filled.glsl
// gl_PointCoord replaced by the varying v_point_coord, the texture coordinate a D3D9 point sprite gets (spirv-cross has no HLSL form of gl_PointCoord); that line is not verbatim
// lines starting with <viewport.clipping> removed (unattached glumpy hooks)
#version 120
varying vec2 v_point_coord;
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

float marker_disc(vec2 P, float size)
{
    return length(P) - size/2;
}
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

/* ---------------------------------------------------------
   Compute antialiased fragment color for a filled shape.

   Parameters:
   -----------

   distance : signed distance to border (in pixels)
   linewidth: Stroke line width (in pixels)
   antialias: Stroke antialiased area (in pixels)
   fill:      Fill color

   Return:
   -------
   Fragment color (vec4)

   --------------------------------------------------------- */

vec4 filled(float distance, float linewidth, float antialias, vec4 bg_color)
{
    vec4 frag_color;
    float t = linewidth/2.0 - antialias;
    float signed_distance = distance;
    float border_distance = abs(signed_distance) - t;
    float alpha = border_distance/antialias;
    alpha = exp(-alpha*alpha);

    if( border_distance < 0.0 )
        frag_color = bg_color;
    else if( signed_distance < 0.0 )
        frag_color = bg_color;
    else
        frag_color = vec4(bg_color.rgb, alpha * bg_color.a);

    return frag_color;
}

vec4 filled(float distance, float linewidth, float antialias, vec4 fg_color, vec4 bg_color)
{
    return filled(distance, linewidth, antialias, fg_color);
}

// Varyings
// ------------------------------------
varying float v_size;
varying vec4  v_color;

// Main
// ------------------------------------
void main()
{

    vec2 P = v_point_coord.xy - vec2(0.5,0.5);
    float point_size = v_size  + 2 * (1.0 + 1.5*1.0);
    float distance = marker_disc(P*point_size, v_size);
    gl_FragColor = filled(distance, 1.0, 1.0, v_color);
}
