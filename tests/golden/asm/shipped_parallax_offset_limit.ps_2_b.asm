ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, -1, 2, 0.5, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
nrm r0.xyz, t1
mov r1.z, c0.x
mul r0.z, c3.z, r1.z
mad r0.z, r0.w, c0.x, -r0.z
mad r0.xy, r0.z, r0, t0
texld r1, r0, s0
texld r0, r0, s1
mad r1.xyz, r1, c3.y, c3.x
nrm r2.xyz, r1
nrm r1.xyz, t2
dp3 r1.x, r2, r1
max r1.x, r1.x, c3.w
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 23 slots (3 texture, 20 arithmetic)
// emit_asm: 1 legalisation slots not in that count (1 vec of a computed value)
