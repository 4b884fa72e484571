ps_2_0
// s0 s0
// s1 s1
dcl t0.xy
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
texld r1, t0, s1
mov r2.x, r0.w
mov r2.yz, r0.zxyw
mov r2.w, r0.z
add r0, r2, r1
mov oC0, r0
// smcheck: 4 slots (2 texture, 2 arithmetic)
// emit_asm: 3 legalisation slots not in that count (3 swizzle cycle)
