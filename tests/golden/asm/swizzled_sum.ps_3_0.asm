ps_3_0
// s0 s0
// s1 s1
dcl_texcoord v0.xy
dcl_2d s0
dcl_2d s1
texld r0, v0.xy, s0
texld r1, v0.xy, s1
add oC0, r0.wxyz, r1
// smcheck: 3 slots (2 texture, 1 arithmetic)
