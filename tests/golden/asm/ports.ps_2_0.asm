ps_2_0
// k c0
// m c1
// s0 s0
dcl t0.xy
dcl t1.xy
dcl_2d s0
mov r1.xy, t1
mad r0.xy, t0, c0, r1
mov r1.xy, c0
mad r0.xy, r0, c1, r1
texld r0, r0, s0
mov oC0, r0
// smcheck: 6 slots (1 texture, 5 arithmetic)
