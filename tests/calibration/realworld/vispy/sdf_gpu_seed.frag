// source: vispy@0.17.0 vispy/visuals/text/_sdf_gpu.py (the frag_seed string)
// license: BSD-3-Clause
// verbatim: lines 8-20
// GPU SDF generation (text atlas), seed pass.
// wrapper: #version 120 (vispy's GLSL version), and the declarations vispy's shader templating would add for the $-variables
// $-template variables filled (lines not verbatim): 
#version 120

uniform sampler2D u_texture;
varying vec2 v_uv;

void main( void )
{
  float pixel = texture2D(u_texture, v_uv).r;
  vec4 myzero = vec4(128. / 255., 128. / 255., 0., 0.);  // Zero
  vec4 myinfinity = vec4(0., 0., 0., 0.);                // Infinity
  // Pixels >= 0.5 are objects, others are background
  gl_FragColor = pixel >= 0.5 ? myzero : myinfinity;
}
