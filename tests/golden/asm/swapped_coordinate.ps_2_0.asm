ps_2_0
// s0 s0
def c0, 2, 0, 0, 0
dcl t0.xy
dcl_2d s0
mul r0.x, t0.y, c0.x
mul r0.y, t0.x, c0.x
texld r0, r0, s0
mov oC0, r0
// smcheck: 3 slots (1 texture, 2 arithmetic)
// emit_asm: 1 legalisation slots not in that count (1 swizzle split)
