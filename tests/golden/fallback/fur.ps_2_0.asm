ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// furMap s0
// colorMap s1
def c3, 0, 1, 0.8000030517578125, -0.7
def c4, 5, -2, -3, -4
def c5, -5, -1, -0.8000030517578125, -0.600006103515625
def c6, -0.4000053405761719, -0.20000457763671875, 0.600006103515625, 0.4000053405761719
def c7, 0.20000457763671875, 3.814697265625e-06, 0.2999992370605469, 0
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
mad r0.xy, r0, c5.x, t0
texld r3, t0, s0
mov r5.x, r0.z
mov r5.y, r0.w
texld r4, r5, s0
texld r5, r1, s0
mov r7.x, r1.z
mov r7.y, r1.w
texld r6, r7, s0
texld r7, r2, s0
texld r8, r0, s0
add r2.z, r3.w, c5.y
cmp r0.z, r2.z, t0.x, r0.z
cmp r0.w, r2.z, t0.y, r0.w
add r2.w, r4.w, c5.z
cmp r2.w, r2.w, c3.x, c3.y
cmp r2.w, r2.z, c3.x, r2.w
cmp r0.z, -r2.w, r0.z, r1.x
cmp r0.w, -r2.w, r0.w, r1.y
add r1.x, r5.w, c5.w
cmp r1.x, r1.x, c3.x, r2.w
cmp r0.zw, -r1.x, r0, r1
add r1.y, r6.w, c6.x
cmp r1.y, r1.y, c3.x, r1.x
cmp r0.z, -r1.y, r0.z, r2.x
cmp r0.w, -r1.y, r0.w, r2.y
add r1.z, r7.w, c6.y
cmp r1.z, r1.z, c3.x, r1.y
cmp r2.x, -r1.z, r0.z, r0.x
cmp r2.y, -r1.z, r0.w, r0.y
texld r0, r2, s1
nrm r9.xyz, t2
cmp r0.w, r2.z, c3.y, c3.z
cmp r3, r2.z, r3, r4
cmp r0.w, -r2.w, r0.w, c6.z
cmp r2, -r2.w, r3, r5
cmp r0.w, -r1.x, r0.w, c6.w
cmp r2, -r1.x, r2, r6
cmp r0.w, -r1.y, r0.w, c7.x
cmp r2, -r1.y, r2, r7
cmp r0.w, -r1.z, r0.w, c7.y
cmp r1, -r1.z, r2, r8
add r0.w, c3.y, -r0.w
mad r0.w, c3.w, r0.w, c3.y
mul r9.xy, r0, r1
mul r9.w, r0.z, r1.z
mul r9.xyw, r9, r0.w
mul r0.xyz, r0, c7.z
cmp r9.xy, -r1.w, r0, r9
cmp r9.w, -r1.w, r0.z, r9.w
max r9.z, r9.z, c3.x
mov r1.x, c2.x
mad r0.xyz, c1, r9.z, r1.x
mul r0.xy, r9, r0
mul r0.z, r9.w, r0.z
mov r0.w, c3.y
mov oC0, r0
// smcheck: 59 slots (7 texture, 52 arithmetic)
// emit_asm: 13 legalisation slots not in that count (9 swizzle split, 4 texld coordinate)

