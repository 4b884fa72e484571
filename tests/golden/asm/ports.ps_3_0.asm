ps_3_0
// k c0
// m c1
// s0 s0
dcl_texcoord v0.xy
dcl_texcoord1 v1.xy
dcl_2d s0
mov r1.xy, v1.xy
mad r0.xy, v0.xy, c0.xy, r1.xy
mov r1.xy, c0.xy
mad r0.xy, r0.xy, c1.xy, r1.xy
texld oC0, r0.xy, s0
// smcheck: 5 slots (1 texture, 4 arithmetic)
