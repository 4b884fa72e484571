ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0, 1, -1, 2
def c4, 5, -2, -3, -4
def c5, -0.8000030517578125, -0.600006103515625, -0.4000053405761719, -0.20000457763671875
def c6, -5, 0.10000038146972656, -0.9000015258789062, 1.100006103515625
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
nrm r8.xyz, t2
add r8.w, r3.w, c3.z
cmp r3, r8.w, r3, r4
cmp r0.z, r8.w, t0.x, r0.z
cmp r0.w, r8.w, t0.y, r0.w
add r2.z, r4.w, c5.x
cmp r2.z, r2.z, c3.x, c3.y
cmp r8.w, r8.w, c3.x, r2.z
cmp r3, -r8.w, r3, r5
cmp r0.z, -r8.w, r0.z, r1.x
cmp r0.w, -r8.w, r0.w, r1.y
add r1.x, r5.w, c5.y
cmp r8.w, r1.x, c3.x, r8.w
cmp r3, -r8.w, r3, r6
cmp r0.zw, -r8.w, r0, r1
add r2.z, r6.w, c5.z
cmp r8.w, r2.z, c3.x, r8.w
cmp r1, -r8.w, r3, r7
cmp r0.z, -r8.w, r0.z, r2.x
cmp r0.w, -r8.w, r0.w, r2.y
add r2.x, r7.w, c5.w
cmp r8.w, r2.x, c3.x, r8.w
mad r0.xy, r0, c6.x, t0
texld r2, r0, s0
cmp r1, -r8.w, r1, r2
cmp r0.x, -r8.w, r0.z, r0.x
cmp r0.y, -r8.w, r0.w, r0.y
mad r2.xyz, r1, c3.w, c3.z
nrm r3.xyz, r2
texld r2, r0, s1
dp3 r8.w, r3, r8
max r8.w, r8.w, c3.x
mul r0.z, r8.x, c0.x
mul r0.w, r8.y, c0.x
rcp r8.x, r8.z
add r8.y, r1.w, c6.y
add r8.z, r1.w, -r8.y
add r3.x, r1.w, c6.z
cmp r3.x, r3.x, c3.x, c3.y
cmp r8.z, r8.z, c3.x, r3.x
add r3.x, r1.w, c6.w
mad r3.y, r0.z, r8.x, r0.x
mad r3.z, r0.w, r8.x, r0.y
mov r4.xy, r3.yzxw
texld r0, r4, s0
cmp r8.x, -r8.z, r8.y, r3.x
cmp r8.y, -r8.z, r1.w, r0.w
add r8.x, r8.y, -r8.x
cmp r8.x, r8.x, c3.x, c3.y
cmp r8.x, -r8.w, c3.x, r8.x
mul r8.yz, c1.zxyw, r8.w
mul r8.w, c1.z, r8.w
mad r0.xy, r8.yzxw, r8.x, c2.x
mad r0.z, r8.w, r8.x, c2.x
mul r0.xyz, r2, r0
mov r0.w, r2.w
mov oC0, r0
// smcheck: 67 slots (8 texture, 59 arithmetic)
// emit_asm: 16 legalisation slots not in that count (10 swizzle split, 5 texld coordinate, 1 vec of a computed value)

