ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// worldUnitsPerUV c3
// nearPlane c4
// farPlane c5
// normalBumpMap s0
// colorMap s1
def c6, 0.9615402221679688, 1, 0, 26
def c7, -1, 2, -2, -3
def c8, -4, -5, -6, -7
def c9, -8, -9, -10, -11
def c10, -12, -13, -14, -0.9615402221679688
def c11, 0.9230804443359375, -0.9230804443359375, 0.8846206665039062, -0.8846206665039062
def c12, 0.846160888671875, -0.846160888671875, 0.8077011108398438, -0.8077011108398438
def c13, 0.7692413330078125, -0.7692413330078125, 0.7307815551757812, -0.7307815551757812
def c14, 0.69232177734375, -0.69232177734375, 0.6538619995117188, -0.6538619995117188
def c15, 0.6154022216796875, -0.6154022216796875, 0.5769424438476562, -0.5769424438476562
def c16, 0.538482666015625, -0.538482666015625, 0.5000228881835938, -0.5000228881835938
def c17, 0.4615631103515625, -0.4615631103515625, -15, 0.42310333251953125
def c18, -0.42310333251953125, -16, 0.3846435546875, -0.3846435546875
def c19, -17, 0.34618377685546875, -0.34618377685546875, -18
def c20, 0.3077239990234375, -0.3077239990234375, -19, 0.26926422119140625
def c21, -0.26926422119140625, -20, 0.2308025360107422, -0.2308025360107422
def c22, -21, 0.19234085083007812, -0.19234085083007812, -22
def c23, 0.15387916564941406, -0.15387916564941406, -23, 0.11541748046875
def c24, -0.11541748046875, -24, 0.07695579528808594, -0.07695579528808594
def c25, -25, 0.038494110107421875, -0.038494110107421875, -26
def c26, 3.24249267578125e-05, 0, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl t3.x
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
mul r0.w, r0.z, c6.w
rcp r0.w, r0.w
mul r1.xy, r1, r0.w
add r1.z, t0.x, -r1.x
add r1.w, t0.y, -r1.y
mad r2.xy, r1, c7.z, t0
mad r2.z, r1.x, c7.w, t0.x
mad r2.w, r1.y, c7.w, t0.y
mad r3.xy, r1, c8.x, t0
mad r3.z, r1.x, c8.y, t0.x
mad r3.w, r1.y, c8.y, t0.y
mad r4.xy, r1, c8.z, t0
mad r4.z, r1.x, c8.w, t0.x
mad r4.w, r1.y, c8.w, t0.y
mad r5.xy, r1, c9.x, t0
mad r5.z, r1.x, c9.y, t0.x
mad r5.w, r1.y, c9.y, t0.y
mad r6.xy, r1, c9.z, t0
mad r6.z, r1.x, c9.w, t0.x
mad r6.w, r1.y, c9.w, t0.y
mad r7.xy, r1, c10.x, t0
mad r7.z, r1.x, c10.y, t0.x
mad r7.w, r1.y, c10.y, t0.y
mad r8.xy, r1, c10.z, t0
texld r9, t0, s0
mov r11.x, r1.z
mov r11.y, r1.w
texld r10, r11, s0
texld r11, r2, s0
mov r13.x, r2.z
mov r13.y, r2.w
texld r12, r13, s0
texld r13, r3, s0
mov r15.x, r3.z
mov r15.y, r3.w
texld r14, r15, s0
texld r15, r4, s0
mov r17.x, r4.z
mov r17.y, r4.w
texld r16, r17, s0
texld r17, r5, s0
mov r19.x, r5.z
mov r19.y, r5.w
texld r18, r19, s0
texld r19, r6, s0
mov r21.x, r6.z
mov r21.y, r6.w
texld r20, r21, s0
texld r21, r7, s0
mov r23.x, r7.z
mov r23.y, r7.w
texld r22, r23, s0
texld r23, r8, s0
add r0.w, r9.w, c7.x
cmp r1.z, r0.w, t0.x, r1.z
cmp r1.w, r0.w, t0.y, r1.w
cmp r8.z, r0.w, c6.y, c6.x
cmp r9, r0.w, r9, r10
add r8.w, r10.w, c10.w
cmp r8.w, r8.w, c6.z, c6.y
cmp r0.w, r0.w, c6.z, r8.w
cmp r1.z, -r0.w, r1.z, r2.x
cmp r1.w, -r0.w, r1.w, r2.y
cmp r2.x, -r0.w, r8.z, c11.x
cmp r9, -r0.w, r9, r11
add r2.y, r11.w, c11.y
cmp r0.w, r2.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r2
cmp r8.z, -r0.w, r2.x, c11.z
cmp r2, -r0.w, r9, r12
add r8.w, r12.w, c11.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r3.x
cmp r1.w, -r0.w, r1.w, r3.y
cmp r3.x, -r0.w, r8.z, c12.x
cmp r2, -r0.w, r2, r13
add r3.y, r13.w, c12.y
cmp r0.w, r3.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r3
cmp r8.z, -r0.w, r3.x, c12.z
cmp r2, -r0.w, r2, r14
add r8.w, r14.w, c12.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r4.x
cmp r1.w, -r0.w, r1.w, r4.y
cmp r4.x, -r0.w, r8.z, c13.x
cmp r2, -r0.w, r2, r15
add r4.y, r15.w, c13.y
cmp r0.w, r4.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r4
cmp r8.z, -r0.w, r4.x, c13.z
cmp r2, -r0.w, r2, r16
add r8.w, r16.w, c13.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r5.x
cmp r1.w, -r0.w, r1.w, r5.y
cmp r5.x, -r0.w, r8.z, c14.x
cmp r2, -r0.w, r2, r17
add r5.y, r17.w, c14.y
cmp r0.w, r5.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r5
cmp r8.z, -r0.w, r5.x, c14.z
cmp r2, -r0.w, r2, r18
add r8.w, r18.w, c14.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r6.x
cmp r1.w, -r0.w, r1.w, r6.y
cmp r6.x, -r0.w, r8.z, c15.x
cmp r2, -r0.w, r2, r19
add r6.y, r19.w, c15.y
cmp r0.w, r6.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r6
cmp r8.z, -r0.w, r6.x, c15.z
cmp r2, -r0.w, r2, r20
add r8.w, r20.w, c15.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r7.x
cmp r1.w, -r0.w, r1.w, r7.y
cmp r7.x, -r0.w, r8.z, c16.x
cmp r2, -r0.w, r2, r21
add r7.y, r21.w, c16.y
cmp r0.w, r7.y, c6.z, r0.w
cmp r1.zw, -r0.w, r1, r7
cmp r8.z, -r0.w, r7.x, c16.z
cmp r2, -r0.w, r2, r22
add r8.w, r22.w, c16.w
cmp r0.w, r8.w, c6.z, r0.w
cmp r1.z, -r0.w, r1.z, r8.x
cmp r1.w, -r0.w, r1.w, r8.y
cmp r3.x, -r0.w, r8.z, c17.x
cmp r2, -r0.w, r2, r23
add r3.y, r23.w, c17.y
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c17.z, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c17.w
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c18.x
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c18.y, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c18.z
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c18.w
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c19.x, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c19.y
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c19.z
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c19.w, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c20.x
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c20.y
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c20.z, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c20.w
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c21.x
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c21.y, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c21.z
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c21.w
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c22.x, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c22.y
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c22.z
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c22.w, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c23.x
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c23.y
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c23.z, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c23.w
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c24.x
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c24.y, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c24.z
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c24.w
cmp r0.w, r3.y, c6.z, r0.w
mad r3.yz, r1.zxyw, c25.x, t0.zxyw
mov r5.xy, r3.yzxw
texld r4, r5, s0
cmp r1.z, -r0.w, r1.z, r3.y
cmp r1.w, -r0.w, r1.w, r3.z
cmp r3.x, -r0.w, r3.x, c25.y
cmp r2, -r0.w, r2, r4
add r3.y, r4.w, c25.z
cmp r0.w, r3.y, c6.z, r0.w
mad r1.xy, r1, c25.w, t0
texld r4, r1, s0
cmp r3.y, -r0.w, r1.z, r1.x
cmp r3.z, -r0.w, r1.w, r1.y
cmp r3.x, -r0.w, r3.x, c26.x
cmp r1.xyz, -r0.w, r2, r4
add r0.w, c6.y, -r3.x
mul r0.w, r0.w, c0.x
mul r0.w, r0.w, c3.x
rcp r1.w, r0.z
mul r1.w, r0.w, r1.w
dp3 r3.x, t1, t1
rsq r3.x, r3.x
rcp r3.x, r3.x
rcp r3.x, r3.x
mad r1.w, r1.w, r3.x, c6.y
mul r1.w, t3.x, r1.w
mov r0.x, c4.x
add r3.x, c5.x, -r0.x
rcp r3.w, r3.x
mov r2.x, c4.x
mul r0.x, c5.x, r2.x
mul r1.w, r3.x, r1.w
rcp r1.w, r1.w
mul r1.w, r0.x, r1.w
mad r1.w, c5.x, r3.w, -r1.w
mov oDepth, r1.w
mad r0.xyz, r1, c7.y, c7.x
nrm r1.xyz, r0
mov r2.xy, r3.yzxw
texld r0, r2, s1
nrm r2.xyz, t2
dp3 r1.x, r1, r2
max r1.x, r1.x, c6.z
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 225 slots (28 texture, 197 arithmetic)
// emit_asm: 54 legalisation slots not in that count (27 swizzle split, 26 texld coordinate, 1 vec of a computed value)

