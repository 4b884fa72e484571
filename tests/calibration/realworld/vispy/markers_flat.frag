// source: vispy@0.17.0 vispy/visuals/markers.py (the _FRAGMENT_SHADER string)
// license: BSD-3-Clause
// verbatim: lines 12-46, lines 284-288, lines 290-293, lines 295-297, lines 300-359
// MarkersVisual fragment shader with all 15 symbols (run-time if/else chain on the symbol id), flat lighting.
// wrapper: #version 120 (vispy's GLSL version), and the declarations vispy's shader templating would add for the $-variables
// $-template variables filled (lines not verbatim): $lighting_functions -> _FLAT_LIGHTING (verbatim), $v_size -> v_size, $pointcoord -> v_texcoord, $marker -> symbol
// the symbol() function is symbol_func as markers.py builds it from symbol_shaders (its $v_size -> v_size), placed before main, plus a final `return 0.0;` (fxc refuses a function without a return on every path, X3507); $pointcoord is the v_texcoord varying vispy uses when it draws markers as quads
// the string's own #version 120 line is replaced by the wrapper's
#version 120
varying float v_size;
varying vec2 v_texcoord;
uniform vec3 u_light_position;
uniform vec3 u_light_color;
uniform float u_light_ambient;
uniform float u_alpha;
uniform float u_antialias;
uniform bool u_spherical;

varying vec4 v_fg_color;
varying vec4 v_bg_color;
varying float v_edgewidth;
varying float v_total_size;
varying float v_depth_middle;
varying float v_alias_ratio;
varying float v_symbol;


bool isnan(float val) {
  return ( val < 0.0 || 0.0 < val || val == 0.0 ) ? false : true;
}

bool isinf(float val) {
    return (val != 0.0 && val * 2.0 == val) ? true : false;
}

// provides `apply_lighting` and `write_depth` functions

vec4 apply_lighting(vec2 pointcoord, vec4 color) {
    return color;
}

void write_depth(vec2 pointcoord) {
    // No-op: leave gl_FragDepth unmodified for early-Z optimization
}



float symbol(vec2 pointcoord, float size, int symbol) {
    if (symbol == 0) {
        // disc
        
float r = length((pointcoord.xy - vec2(0.5,0.5))*size);
r -= v_size/2.;
return r;

    } else if (symbol == 1) {
        // arrow
        
const float sqrt2 = sqrt(2.);
float half_size = v_size/2.;
float ady = abs(pointcoord.y -.5)*size;
float dx = (pointcoord.x -.5)*size;
float r1 = abs(dx) + ady - half_size;
float r2 = dx + 0.25*v_size + ady - half_size;
float r = max(r1,-r2);
return r/sqrt2;//account for slanted edge and correct for width

    } else if (symbol == 2) {
        // ring
        
float r1 = length((pointcoord.xy - vec2(0.5,0.5))*size) - v_size/2.;
float r2 = length((pointcoord.xy - vec2(0.5,0.5))*size) - v_size/4.;
float r = max(r1,-r2);
return r;

    } else if (symbol == 3) {
        // clobber
        
const float sqrt3 = sqrt(3.);
const float PI = 3.14159265358979323846264;
const float t1 = -PI/2;
float circle_radius = 0.32 * v_size;
float center_shift = 0.36/sqrt3 * v_size;
//total size (horizontal) = 2*circle_radius + sqrt3*center_shirt = v_size
vec2  c1 = vec2(cos(t1),sin(t1))*center_shift;
const float t2 = t1+2*PI/3;
vec2  c2 = vec2(cos(t2),sin(t2))*center_shift;
const float t3 = t2+2*PI/3;
vec2  c3 = vec2(cos(t3),sin(t3))*center_shift;
//xy is shift to center marker vertically
vec2 xy = (pointcoord.xy-vec2(0.5,0.5))*size + vec2(0.,-0.25*center_shift);
float r1 = length(xy - c1) - circle_radius;
float r2 = length(xy - c2) - circle_radius;
float r3 = length(xy - c3) - circle_radius;
float r = min(min(r1,r2),r3);
return r;

    } else if (symbol == 4) {
        // square
        
float r = max(abs(pointcoord.x -.5)*size, abs(pointcoord.y -.5)*size);
r -= v_size/2.;
return r;

    } else if (symbol == 5) {
        // x
        
vec2 rotcoord = vec2((pointcoord.x + pointcoord.y - 1.) / sqrt(2.),
 (pointcoord.y - pointcoord.x) / sqrt(2.));
//vbar
float r1 = abs(rotcoord.x)*size - v_size/6.;
float r2 = abs(rotcoord.y)*size - v_size/2.;
float vbar = max(r1,r2);
//hbar
float r3 = abs(rotcoord.y)*size - v_size/6.;
float r4 = abs(rotcoord.x)*size - v_size/2.;
float hbar = max(r3,r4);
return min(vbar, hbar);

    } else if (symbol == 6) {
        // diamond
        
float r = abs(pointcoord.x -.5)*size + abs(pointcoord.y -.5)*size;
r -= v_size/2.;
return r / sqrt(2.);//account for slanted edge and correct for width

    } else if (symbol == 7) {
        // vbar
        
float r1 = abs(pointcoord.x - 0.5)*size - v_size/6.;
float r3 = abs(pointcoord.y - 0.5)*size - v_size/2.;
float r = max(r1,r3);
return r;

    } else if (symbol == 8) {
        // hbar
        
float r2 = abs(pointcoord.y - 0.5)*size - v_size/6.;
float r3 = abs(pointcoord.x - 0.5)*size - v_size/2.;
float r = max(r2,r3);
return r;

    } else if (symbol == 9) {
        // cross
        
//vbar
float r1 = abs(pointcoord.x - 0.5)*size - v_size/6.;
float r2 = abs(pointcoord.y - 0.5)*size - v_size/2.;
float vbar = max(r1,r2);
//hbar
float r3 = abs(pointcoord.y - 0.5)*size - v_size/6.;
float r4 = abs(pointcoord.x - 0.5)*size - v_size/2.;
float hbar = max(r3,r4);
return min(vbar, hbar);

    } else if (symbol == 10) {
        // tailed_arrow
        
const float sqrt2 = sqrt(2.);
float half_size = v_size/2.;
float ady = abs(pointcoord.y -.5)*size;
float dx = (pointcoord.x -.5)*size;
float r1 = abs(dx) + ady - half_size;
float r2 = dx + 0.25*v_size + ady - half_size;
float arrow = max(r1,-r2);
//hbar
float upper_bottom_edges = ady - v_size/8./sqrt2;
float left_edge = -dx - half_size;
float right_edge = dx + ady - half_size;
float hbar = max(upper_bottom_edges, left_edge);
float scale = 1.; //rescaling for slanted edge
if (right_edge >= hbar)
{
hbar = right_edge;
scale = sqrt2;
}
if (arrow <= hbar)
{
return arrow / sqrt2;//account for slanted edge and correct for width
}
else
{
return hbar / scale;
}

    } else if (symbol == 11) {
        // triangle_up
        
float height = v_size*sqrt(3.)/2.;
float bottom = ((pointcoord.y - 0.5)*size - height/2.);
float rotated_y = sqrt(3.)/2. * (pointcoord.x - 0.5) * size
  - 0.5 * ((pointcoord.y - 0.5)*size - height/6.) + height/6.;
float right_edge = (rotated_y - height/2.);
float cc_rotated_y = -sqrt(3.)/2. * (pointcoord.x - 0.5)*size
  - 0.5 * ((pointcoord.y - 0.5)*size - height/6.) + height/6.;
float left_edge = (cc_rotated_y - height/2.);
float slanted_edges = max(right_edge, left_edge);
return max(slanted_edges, bottom);

    } else if (symbol == 12) {
        // triangle_down
        
float height = -v_size*sqrt(3.)/2.;
float bottom = -((pointcoord.y - 0.5)*size - height/2.);
float rotated_y = sqrt(3.)/2. * (pointcoord.x - 0.5) * size
- 0.5 * ((pointcoord.y - 0.5)*size - height/6.) + height/6.;
float right_edge = -(rotated_y - height/2.);
float cc_rotated_y = -sqrt(3.)/2. * (pointcoord.x - 0.5)*size
- 0.5 * ((pointcoord.y - 0.5)*size - height/6.) + height/6.;
float left_edge = -(cc_rotated_y - height/2.);
float slanted_edges = max(right_edge, left_edge);
return max(slanted_edges, bottom);

    } else if (symbol == 13) {
        // star
        
float star = -10000.;
const float PI2_5 = 3.141592653589*2./5.;
const float PI2_20 = 3.141592653589/10.;  //PI*2/20
// downwards shift to that the marker center is halfway vertically
// between the top of the upward spike (y = -v_size/2.)
// and the bottom of one of two downward spikes
// (y = +v_size/2.*cos(2.*pi/10.) approx +v_size/2.*0.8)
// center is at -v_size/2.*0.1
float shift_y = -0.05*v_size;
// first spike upwards,
// rotate spike by 72 deg four times to complete the star
for (int i = 0; i <= 4; i++)
{
//if not the first spike, rotate it upwards
float x = (pointcoord.x - 0.5)*size;
float y = (pointcoord.y - 0.5)*size;
float spike_rot_angle = float(i) * PI2_5;
float cosangle = cos(spike_rot_angle);
float sinangle = sin(spike_rot_angle);
float spike_x = x;
float spike_y = y + shift_y;
if (i > 0)
{
spike_x = cosangle * x - sinangle * (y + shift_y);
spike_y = sinangle * x + cosangle * (y + shift_y);
}
// in the frame where the spike is upwards:
// rotate 18 deg the zone x < 0 around the top of the star
// (point whose coords are -s/2, 0 where s is the size of the marker)
// compute y coordonates as well because
// we do a second rotation to put the spike at its final position
float rot_center_y = -v_size/2.;
float rot18x = cos(PI2_20) * spike_x
- sin(PI2_20) * (spike_y - rot_center_y);
//rotate -18 deg the zone x > 0 arount the top of the star
float rot_18x = cos(PI2_20) * spike_x
+ sin(PI2_20) * (spike_y - rot_center_y);
float bottom = spike_y - v_size/10.;
// max(left edge, right edge)
float spike = max(bottom, max(rot18x, -rot_18x));
if (i == 0)
{// first spike, skip the rotation
star = spike;
}
else // i > 0
{
star = min(star, spike);
}
}
return star;

    } else if (symbol == 14) {
        // cross_lines
        
//vbar
float r1 = abs(pointcoord.x - 0.5)*size;
float r2 = abs(pointcoord.y - 0.5)*size - v_size/2;
float vbar = max(r1,r2);
//hbar
float r3 = abs(pointcoord.y - 0.5)*size;
float r4 = abs(pointcoord.x - 0.5)*size - v_size/2;
float hbar = max(r3,r4);
return min(vbar, hbar);

    }
    return 0.0;
}
void main()
{
    // Discard plotting marker body and edge if zero-size or nan/inf.
    // Sometimes edgewidth becomes nan/inf even if size is not exactly zero here due to float
    // imprecision. We really are checking for `a_size == 0`, but this is the fragment shader proxy
    if (v_size <= 0. || isnan(v_size) || isinf(v_size) || isnan(v_edgewidth) || isinf(v_edgewidth))
        discard;

    float edgealphafactor = min(v_edgewidth, 1.0);

    float size = v_size + 4.*(v_edgewidth + 1.5*u_antialias);
    // factor 6 for acute edge angles that need room as for star marker

    // The marker function needs to be linked with this shader
    vec2 pointcoord = v_texcoord;
    float r = symbol(pointcoord, v_total_size, int(v_symbol));

    // it takes into account an antialising layer
    // of size u_antialias inside the edge
    // r:
    // [-e/2-a, -e/2+a] antialising face-edge
    // [-e/2+a, e/2-a] core edge (center 0, diameter e-2a = 2t)
    // [e/2-a, e/2+a] antialising edge-background
    // use max because we don't want negative transition zone
    float t = max(0.5*v_edgewidth - u_antialias, 0);
    float d = abs(r) - t;

    if (r > 0.5*v_edgewidth + u_antialias)
    {
        // out of the marker (beyond the outer edge of the edge
        // including transition zone due to antialiasing)
        discard;
    }

    vec4 facecolor = apply_lighting(pointcoord, v_bg_color);
    vec4 edgecolor = apply_lighting(pointcoord, vec4(v_fg_color.rgb, edgealphafactor*v_fg_color.a));

    if (d < 0.0)
    {
        // inside the width of the edge
        // (core, out of the transition zone for antialiasing)
        gl_FragColor = edgecolor;
    }
    else if (v_edgewidth == 0.)
    {// no edge
        if (r > -u_antialias)
        {// outside
            float alpha = 1.0 + r/u_antialias;
            alpha = exp(-alpha*alpha);
            gl_FragColor = vec4(facecolor.rgb, alpha*facecolor.a);
        }
        else
        {// inside
            gl_FragColor = facecolor;
        }
    }
    else
    {// non-zero edge
        float alpha = d/u_antialias;
        alpha = exp(-alpha*alpha);
        if (r > 0.)
        {
            // outer part of the edge: fade out into the background...
            gl_FragColor = vec4(edgecolor.rgb, alpha*edgecolor.a);
        }
        else
        {
            // inner part of the edge: fade into the face color
            gl_FragColor = mix(facecolor, edgecolor, alpha);
        }
    }

    // Apply depth change if spherical mode is active
    write_depth(pointcoord);
}
