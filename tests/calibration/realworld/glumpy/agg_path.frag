// source: glumpy@1.2.1 glumpy/library/collections/agg-path.frag
// license: BSD-3-Clause
// verbatim: lines 9-266
// antialiased thick path (polyline) with joins and caps.
// wrapper: #version 120 (glumpy's default GLSL version)
// #include "..." files inlined verbatim once each, as glumpy's preprocessor resolves them from glumpy/library/: antialias/antialias.glsl, antialias/stroke.glsl, antialias/filled.glsl, antialias/outline.glsl, antialias/caps.glsl
// lines starting with <viewport.clipping> removed (unattached glumpy hooks)
#version 120
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

/* ---------------------------------------------------------
   Compute antialiased fragment color for a stroke line.

   Parameters:
   -----------

   distance : signed distance to border (in pixels)
   linewidth: Stroke line width (in pixels)
   antialias: Stroke antialiased area (in pixels)
   stroke:    Stroke color

   Return:
   -------
   Fragment color (vec4)

   --------------------------------------------------------- */

vec4 stroke(float distance, float linewidth, float antialias, vec4 fg_color)
{
    vec4 frag_color;
    float t = linewidth/2.0 - antialias;
    float signed_distance = distance;
    float border_distance = abs(signed_distance) - t;
    float alpha = border_distance/antialias;
    alpha = exp(-alpha*alpha);

    if( border_distance < 0.0 )
        frag_color = fg_color;
    else
        frag_color = vec4(fg_color.rgb, fg_color.a * alpha);

    return frag_color;
}

vec4 stroke(float distance, float linewidth, float antialias, vec4 fg_color, vec4 bg_color)
{
    return stroke(distance, linewidth, antialias, fg_color);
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
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

/* ---------------------------------------------------------
   Compute antialiased fragment color for an outlined shape.

   Parameters:
   -----------

   distance : signed distance to border (in pixels)
   linewidth: Stroke line width (in pixels)
   antialias: Stroke antialiased area (in pixels)
   stroke:    Stroke color
   fill:      Fill color

   Return:
   -------
   Fragment color (vec4)

   --------------------------------------------------------- */

vec4 outline(float distance, float linewidth, float antialias, vec4 fg_color, vec4 bg_color)
{
    vec4 frag_color;
    float t = linewidth/2.0 - antialias;
    float signed_distance = distance;
    float border_distance = abs(signed_distance) - t;
    float alpha = border_distance/antialias;
    alpha = exp(-alpha*alpha);

    if( border_distance < 0.0 )
        frag_color = fg_color;
    else if( signed_distance < 0.0 )
        frag_color = mix(bg_color, fg_color, sqrt(alpha));
    else {
        if( abs(signed_distance) < (linewidth/2.0 + antialias) ) {
            frag_color = vec4(fg_color.rgb, fg_color.a * alpha);
        } else {
            discard;
        }
    }
    return frag_color;
}
// -----------------------------------------------------------------------------
// Copyright (c) 2009-2016 Nicolas P. Rougier. All rights reserved.
// Distributed under the (new) BSD License.
// -----------------------------------------------------------------------------

// Cap types
// ----------------------------
const int CAP_NONE         = 0;
const int CAP_ROUND        = 1;
const int CAP_TRIANGLE_IN  = 2;
const int CAP_TRIANGLE_OUT = 3;
const int CAP_SQUARE       = 4;
const int CAP_BUTT         = 5;


/* ---------------------------------------------------------
   Compute antialiased fragment color for a line cap.
   Require the stroke function.

   Parameters:
   -----------

   type     : Type of cap
   dx,dy    : signed distances to cap point (in pixels)
   linewidth: Stroke line width (in pixels)
   antialias: Stroke antialiased area (in pixels)
   stroke:    Stroke color

   Return:
   -------
   Fragment color (vec4)

   --------------------------------------------------------- */
vec4 cap(int type, float dx, float dy, float linewidth, float antialias, vec4 color)
{
    float d = 0.0;
    dx = abs(dx);
    dy = abs(dy);
    float t = linewidth/2.0 - antialias;

    // Round
    if (type == CAP_ROUND)
        d = sqrt(dx*dx+dy*dy);

    // Square
    else if (type == CAP_SQUARE)
        d = max(dx,dy);

    // Butt
    else if (type == CAP_BUTT)
        d = max(dx+t,dy);

    // Triangle in
    else if (type == CAP_TRIANGLE_IN)
        d = (dx+abs(dy));

    // Triangle out
    else if (type == CAP_TRIANGLE_OUT)
        d = max(abs(dy),(t+dx-abs(dy)));

    // None
    else
        discard;

    return stroke(d, linewidth, antialias, color);
}

// Varyings
// ------------------------------------
varying vec2  v_caps;
varying vec4  v_color;
varying float v_length;
varying vec2  v_texcoord;
varying float v_linewidth;
varying float v_antialias;
varying float v_miter_limit;
varying vec2  v_bevel_distance;

void main()
{
    float distance = v_texcoord.y;

    if (v_caps.x < 0.0)
    {
        gl_FragColor = cap(1, v_texcoord.x, v_texcoord.y,
                           v_linewidth, v_antialias, v_color);
        // Do not return here or clipping won't be enforced
        // return;
    }
    else if (v_caps.y > v_length)
    {
        gl_FragColor = cap(1, v_texcoord.x-v_length, v_texcoord.y,
                           v_linewidth, v_antialias, v_color);
        // Do not return here or clipping won't be enforced
        // return;
    }

     // Round join (instead of miter)
     if (v_texcoord.x < 0.0) {
         distance = length(v_texcoord);
     } else if(v_texcoord.x > v_length) {
         distance = length(v_texcoord - vec2(v_length, 0.0));
     } else {
        // Miter limit
        float t = (v_miter_limit-1.0)*(v_linewidth/2.0) + v_antialias;
        if( (v_texcoord.x < 0.0) && (v_bevel_distance.x > (abs(distance) + t)) )
        {
            distance = v_bevel_distance.x - t;
        }
        else if( (v_texcoord.x > v_length) && (v_bevel_distance.y > (abs(distance) + t)) )
        {
            distance = v_bevel_distance.y - t;
        }
        gl_FragColor = stroke(distance, v_linewidth, v_antialias, v_color);
    }

}
