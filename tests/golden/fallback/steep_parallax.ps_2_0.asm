ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 7, -2, -3, -4
def c5, -0.857147216796875, -0.71429443359375, -0.571441650390625, -0.4285850524902344
def c6, -5, -0.28572845458984375, -6, -0.14287185668945312
def c7, -7, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mul r0.xy, r1, r1.z
add r0.z, t0.x, -r0.x
add r0.w, t0.y, -r0.y
mad r1.xy, r0, c4.y, t0
mad r1.z, r0.x, c4.z, t0.x
mad r1.w, r0.y, c4.z, t0.y
mad r2.xy, r0, c4.w, t0
texld r3, t0, s0
mov r5.x, r0.z
mov r5.y, r0.w
texld r4, r5, s0
texld r5, r1, s0
mov r7.x, r1.z
mov r7.y, r1.w
texld r6, r7, s0
texld r7, r2, s0
add r2.z, r3.w, c3.z
cmp r0.z, r2.z, t0.x, r0.z
cmp r0.w, r2.z, t0.y, r0.w
cmp r3, r2.z, r3, r4
add r2.w, r4.w, c5.x
cmp r2.w, r2.w, c3.x, c3.y
cmp r2.z, r2.z, c3.x, r2.w
cmp r0.z, -r2.z, r0.z, r1.x
cmp r0.w, -r2.z, r0.w, r1.y
cmp r3, -r2.z, r3, r5
add r2.w, r5.w, c5.y
cmp r1.x, r2.w, c3.x, r2.z
cmp r0.zw, -r1.x, r0, r1
cmp r3, -r1.x, r3, r6
add r2.z, r6.w, c5.z
cmp r2.z, r2.z, c3.x, r1.x
cmp r0.z, -r2.z, r0.z, r2.x
cmp r0.w, -r2.z, r0.w, r2.y
cmp r1, -r2.z, r3, r7
add r2.x, r7.w, c5.w
cmp r2.x, r2.x, c3.x, r2.z
mad r2.yz, r0.zxyw, c6.x, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c6.y
cmp r2.x, r2.y, c3.x, r2.x
mad r2.yz, r0.zxyw, c6.z, t0.zxyw
mov r4.xy, r2.yzxw
texld r3, r4, s0
cmp r0.z, -r2.x, r0.z, r2.y
cmp r0.w, -r2.x, r0.w, r2.z
cmp r1, -r2.x, r1, r3
add r2.y, r3.w, c6.w
cmp r2.x, r2.y, c3.x, r2.x
mad r0.xy, r0, c7.x, t0
texld r3, r0, s0
cmp r2.y, -r2.x, r0.z, r0.x
cmp r2.z, -r2.x, r0.w, r0.y
cmp r0.xyz, -r2.x, r1, r3
mad r0.xyz, r0, c3.w, c3.z
nrm r1.xyz, r0
mov r3.xy, r2.yzxw
texld r0, r3, s1
nrm r2.xyz, t2
dp3 r1.x, r1, r2
max r1.x, r1.x, c3.x
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 64 slots (9 texture, 55 arithmetic)
// emit_asm: 16 legalisation slots not in that count (8 swizzle split, 7 texld coordinate, 1 vec of a computed value)

