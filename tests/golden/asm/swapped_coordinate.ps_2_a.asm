ps_2_x
// s0 s0
def c0, 2, 0, 0, 0
dcl t0.xy
dcl_2d s0
mul r0.xy, t0.yx, c0.x
texld r0, r0, s0
mov oC0, r0
// smcheck: 3 slots (1 texture, 2 arithmetic)
