ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// furMap s0
// colorMap s1
def c3, 0.9629669189453125, 1, 0, -0.7
def c4, 27, -2, -3, -4
def c5, -5, -6, -7, -8
def c6, -9, -10, -11, -12
def c7, -13, -14, -1, -0.9629669189453125
def c8, 0.925933837890625, -0.925933837890625, 0.8889007568359375, -0.8889007568359375
def c9, 0.85186767578125, -0.85186767578125, 0.8148345947265625, -0.8148345947265625
def c10, 0.777801513671875, -0.777801513671875, 0.7407684326171875, -0.7407684326171875
def c11, 0.7037353515625, -0.7037353515625, 0.6667022705078125, -0.6667022705078125
def c12, 0.629669189453125, -0.629669189453125, 0.5926361083984375, -0.5926361083984375
def c13, 0.55560302734375, -0.55560302734375, 0.5185699462890625, -0.5185699462890625
def c14, 0.4815330505371094, -0.4815330505371094, -15, 0.44449615478515625
def c15, -0.44449615478515625, -16, 0.4074592590332031, -0.4074592590332031
def c16, -17, 0.37042236328125, -0.37042236328125, -18
def c17, 0.3333854675292969, -0.3333854675292969, -19, 0.29634857177734375
def c18, -0.29634857177734375, -20, 0.2593116760253906, -0.2593116760253906
def c19, -21, 0.2222747802734375, -0.2222747802734375, -22
def c20, 0.18523788452148438, -0.18523788452148438, -23, 0.14820098876953125
def c21, -0.14820098876953125, -24, 0.11116409301757812, -0.11116409301757812
def c22, -25, 0.074127197265625, -0.074127197265625, -26
def c23, 0.037090301513671875, -0.037090301513671875, -27, 5.340576171875e-05
def c24, 0.2999992370605469, 0, 0, 0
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
mad r2.z, r0.x, c5.x, t0.x
mad r2.w, r0.y, c5.x, t0.y
mad r3.xy, r0, c5.y, t0
mad r3.z, r0.x, c5.z, t0.x
mad r3.w, r0.y, c5.z, t0.y
mad r4.xy, r0, c5.w, t0
mad r4.z, r0.x, c6.x, t0.x
mad r4.w, r0.y, c6.x, t0.y
mad r5.xy, r0, c6.y, t0
mad r5.z, r0.x, c6.z, t0.x
mad r5.w, r0.y, c6.z, t0.y
mad r6.xy, r0, c6.w, t0
mad r6.z, r0.x, c7.x, t0.x
mad r6.w, r0.y, c7.x, t0.y
mad r7.xy, r0, c7.y, t0
texld r8, t0, s0
mov r10.x, r0.z
mov r10.y, r0.w
texld r9, r10, s0
texld r10, r1, s0
mov r12.x, r1.z
mov r12.y, r1.w
texld r11, r12, s0
texld r12, r2, s0
mov r14.x, r2.z
mov r14.y, r2.w
texld r13, r14, s0
texld r14, r3, s0
mov r16.x, r3.z
mov r16.y, r3.w
texld r15, r16, s0
texld r16, r4, s0
mov r18.x, r4.z
mov r18.y, r4.w
texld r17, r18, s0
texld r18, r5, s0
mov r20.x, r5.z
mov r20.y, r5.w
texld r19, r20, s0
texld r20, r6, s0
mov r22.x, r6.z
mov r22.y, r6.w
texld r21, r22, s0
texld r22, r7, s0
nrm r23.xyz, t2
add r7.z, r8.w, c7.z
cmp r0.z, r7.z, t0.x, r0.z
cmp r0.w, r7.z, t0.y, r0.w
cmp r7.w, r7.z, c3.y, c3.x
cmp r8, r7.z, r8, r9
add r23.x, r9.w, c7.w
cmp r23.x, r23.x, c3.z, c3.y
cmp r7.z, r7.z, c3.z, r23.x
cmp r0.z, -r7.z, r0.z, r1.x
cmp r0.w, -r7.z, r0.w, r1.y
cmp r7.w, -r7.z, r7.w, c8.x
cmp r8, -r7.z, r8, r10
add r1.x, r10.w, c8.y
cmp r7.z, r1.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r1
cmp r7.w, -r7.z, r7.w, c8.z
cmp r1, -r7.z, r8, r11
add r23.x, r11.w, c8.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r2.x
cmp r0.w, -r7.z, r0.w, r2.y
cmp r7.w, -r7.z, r7.w, c9.x
cmp r1, -r7.z, r1, r12
add r2.x, r12.w, c9.y
cmp r7.z, r2.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r2
cmp r7.w, -r7.z, r7.w, c9.z
cmp r1, -r7.z, r1, r13
add r23.x, r13.w, c9.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r3.x
cmp r0.w, -r7.z, r0.w, r3.y
cmp r7.w, -r7.z, r7.w, c10.x
cmp r1, -r7.z, r1, r14
add r3.x, r14.w, c10.y
cmp r7.z, r3.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r3
cmp r7.w, -r7.z, r7.w, c10.z
cmp r1, -r7.z, r1, r15
add r23.x, r15.w, c10.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r4.x
cmp r0.w, -r7.z, r0.w, r4.y
cmp r7.w, -r7.z, r7.w, c11.x
cmp r1, -r7.z, r1, r16
add r4.x, r16.w, c11.y
cmp r7.z, r4.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r4
cmp r7.w, -r7.z, r7.w, c11.z
cmp r1, -r7.z, r1, r17
add r23.x, r17.w, c11.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r5.x
cmp r0.w, -r7.z, r0.w, r5.y
cmp r7.w, -r7.z, r7.w, c12.x
cmp r1, -r7.z, r1, r18
add r5.x, r18.w, c12.y
cmp r7.z, r5.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r5
cmp r7.w, -r7.z, r7.w, c12.z
cmp r1, -r7.z, r1, r19
add r23.x, r19.w, c12.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r6.x
cmp r0.w, -r7.z, r0.w, r6.y
cmp r7.w, -r7.z, r7.w, c13.x
cmp r1, -r7.z, r1, r20
add r6.x, r20.w, c13.y
cmp r7.z, r6.x, c3.z, r7.z
cmp r0.zw, -r7.z, r0, r6
cmp r7.w, -r7.z, r7.w, c13.z
cmp r1, -r7.z, r1, r21
add r23.x, r21.w, c13.w
cmp r7.z, r23.x, c3.z, r7.z
cmp r0.z, -r7.z, r0.z, r7.x
cmp r0.w, -r7.z, r0.w, r7.y
cmp r7.x, -r7.z, r7.w, c14.x
cmp r1, -r7.z, r1, r22
add r7.y, r22.w, c14.y
cmp r7.y, r7.y, c3.z, r7.z
mad r7.z, r0.x, c14.z, t0.x
mad r7.w, r0.y, c14.z, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c14.w
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c15.x
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c15.y, t0.x
mad r7.w, r0.y, c15.y, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c15.z
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c15.w
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c16.x, t0.x
mad r7.w, r0.y, c16.x, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c16.y
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c16.z
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c16.w, t0.x
mad r7.w, r0.y, c16.w, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c17.x
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c17.y
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c17.z, t0.x
mad r7.w, r0.y, c17.z, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c17.w
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c18.x
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c18.y, t0.x
mad r7.w, r0.y, c18.y, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c18.z
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c18.w
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c19.x, t0.x
mad r7.w, r0.y, c19.x, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c19.y
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c19.z
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c19.w, t0.x
mad r7.w, r0.y, c19.w, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c20.x
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c20.y
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c20.z, t0.x
mad r7.w, r0.y, c20.z, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c20.w
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c21.x
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c21.y, t0.x
mad r7.w, r0.y, c21.y, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c21.z
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c21.w
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c22.x, t0.x
mad r7.w, r0.y, c22.x, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c22.y
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c22.z
cmp r7.y, r7.z, c3.z, r7.y
mad r7.z, r0.x, c22.w, t0.x
mad r7.w, r0.y, c22.w, t0.y
mov r3.x, r7.z
mov r3.y, r7.w
texld r2, r3, s0
cmp r0.zw, -r7.y, r0, r7
cmp r7.x, -r7.y, r7.x, c23.x
cmp r1, -r7.y, r1, r2
add r7.z, r2.w, c23.y
cmp r7.y, r7.z, c3.z, r7.y
mad r0.xy, r0, c23.z, t0
texld r2, r0, s0
cmp r7.z, -r7.y, r0.z, r0.x
cmp r7.w, -r7.y, r0.w, r0.y
cmp r7.x, -r7.y, r7.x, c23.w
cmp r0, -r7.y, r1, r2
mov r2.x, r7.z
mov r2.y, r7.w
texld r1, r2, s1
add r1.w, c3.y, -r7.x
mad r1.w, c3.w, r1.w, c3.y
mul r23.xy, r1, r0
mul r23.w, r1.z, r0.z
mul r23.xyw, r23, r1.w
mul r1.xyz, r1, c24.x
cmp r23.xy, -r0.w, r1, r23
cmp r23.w, -r0.w, r1.z, r23.w
max r23.z, r23.z, c3.z
mov r1.x, c2.x
mad r0.xyz, c1, r23.z, r1.x
mul r0.xy, r23, r0
mul r0.z, r23.w, r0.z
mov r0.w, c3.y
mov oC0, r0
// smcheck: 213 slots (29 texture, 184 arithmetic)
// emit_asm: 71 legalisation slots not in that count (31 swizzle split, 40 texld coordinate)

