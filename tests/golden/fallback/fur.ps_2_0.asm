ps_2_0
// bumpScale c0
// lightColor c1
// ambient c2
// furMap s0
// colorMap s1
def c3, 0, 1, 0.8000030517578125, -0.7
def c4, 5, -1, -0.8000030517578125, -0.600006103515625
def c5, -0.4000053405761719, -0.20000457763671875, 0.600006103515625, 0.4000053405761719
def c6, 0.20000457763671875, 3.814697265625e-06, 0.2999992370605469, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r1.z, r0.z, c4.x
rcp r1.z, r1.z
mad r0.xy, -r1, r1.z, t0
mad r0.z, -r1.x, r1.z, r0.x
mad r0.w, -r1.y, r1.z, r0.y
mad r2.x, -r1.x, r1.z, r0.z
mad r2.y, -r1.y, r1.z, r0.w
mad r2.z, -r1.x, r1.z, r2.x
mad r2.w, -r1.y, r1.z, r2.y
mad r1.x, -r1.x, r1.z, r2.z
mad r1.y, -r1.y, r1.z, r2.w
texld r3, t0, s0
texld r4, r0, s0
mov r6.x, r0.z
mov r6.y, r0.w
texld r5, r6, s0
texld r6, r2, s0
mov r8.x, r2.z
mov r8.y, r2.w
texld r7, r8, s0
texld r8, r1, s0
add r1.z, r3.w, c4.y
cmp r0.xy, r1.z, t0, r0
add r1.w, r4.w, c4.z
cmp r1.w, r1.w, c3.x, c3.y
cmp r1.w, r1.z, c3.x, r1.w
cmp r0.x, -r1.w, r0.x, r0.z
cmp r0.y, -r1.w, r0.y, r0.w
add r0.z, r5.w, c4.w
cmp r0.z, r0.z, c3.x, r1.w
cmp r2.xy, -r0.z, r0, r2
add r0.x, r6.w, c5.x
cmp r0.x, r0.x, c3.x, r0.z
cmp r0.y, -r0.x, r2.x, r2.z
cmp r0.w, -r0.x, r2.y, r2.w
add r2.x, r7.w, c5.y
cmp r2.x, r2.x, c3.x, r0.x
cmp r0.y, -r2.x, r0.y, r1.x
cmp r0.w, -r2.x, r0.w, r1.y
mov r1.x, r0.y
mov r1.y, r0.w
texld r9, r1, s1
nrm r10.xyz, t2
cmp r9.w, r1.z, c3.y, c3.z
cmp r3, r1.z, r3, r4
cmp r9.w, -r1.w, r9.w, c5.z
cmp r1, -r1.w, r3, r5
cmp r9.w, -r0.z, r9.w, c5.w
cmp r1, -r0.z, r1, r6
cmp r9.w, -r0.x, r9.w, c6.x
cmp r0, -r0.x, r1, r7
cmp r9.w, -r2.x, r9.w, c6.y
cmp r0, -r2.x, r0, r8
add r9.w, c3.y, -r9.w
mad r9.w, c3.w, r9.w, c3.y
mul r10.xy, r9, r0
mul r10.w, r9.z, r0.z
mul r10.xyw, r10, r9.w
mul r1.xyz, r9, c6.z
cmp r10.xy, -r0.w, r1, r10
cmp r10.w, -r0.w, r1.z, r10.w
max r10.z, r10.z, c3.x
mov r1.x, c2.x
mad r0.xyz, c1, r10.z, r1.x
mul r0.xy, r10, r0
mul r0.z, r10.w, r0.z
mov r0.w, c3.y
mov oC0, r0
// smcheck: 58 slots (7 texture, 51 arithmetic)
// emit_asm: 16 legalisation slots not in that count (10 swizzle split, 6 texld coordinate)

