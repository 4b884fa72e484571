ps_2_x
// s0 s0
// s1 s1
dcl t0.xy
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
texld r1, t0, s1
add r0, r0.wxyz, r1
mov oC0, r0
// smcheck: 4 slots (2 texture, 2 arithmetic)
