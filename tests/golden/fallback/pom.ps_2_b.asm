ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, 0.9629669189453125, 1, 0, 0.037036895751953125
def c4, -1, 2, -2, -3
def c5, -4, -5, -6, -7
def c6, -8, -9, -10, -11
def c7, -12, -13, -14, -0.9629669189453125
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
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
rcp r1.z, r0.z
mul r0.xy, r1, r1.z
mul r0.xy, r0, c3.w
add r0.z, t0.x, -r0.x
add r0.w, t0.y, -r0.y
mad r1.xy, r0, c4.z, t0
mad r1.z, r0.x, c4.w, t0.x
mad r1.w, r0.y, c4.w, t0.y
mad r2.xy, r0, c5.x, t0
mad r2.z, r0.x, c5.y, t0.x
mad r2.w, r0.y, c5.y, t0.y
mad r3.xy, r0, c5.z, t0
mad r3.z, r0.x, c5.w, t0.x
mad r3.w, r0.y, c5.w, t0.y
mad r4.xy, r0, c6.x, t0
mad r4.z, r0.x, c6.y, t0.x
mad r4.w, r0.y, c6.y, t0.y
mad r5.xy, r0, c6.z, t0
mad r5.z, r0.x, c6.w, t0.x
mad r5.w, r0.y, c6.w, t0.y
mad r6.xy, r0, c7.x, t0
mad r6.z, r0.x, c7.y, t0.x
mad r6.w, r0.y, c7.y, t0.y
mad r7.xy, r0, c7.z, t0
texld r8, t0, s0
mov r10.x, r0.z
mov r10.y, r0.w
texld r9, r10, s0
texld r10, r1, s0
mov r8.x, r1.z
mov r8.y, r1.w
texld r11, r8, s0
texld r12, r2, s0
mov r8.x, r2.z
mov r8.y, r2.w
texld r13, r8, s0
texld r14, r3, s0
mov r8.x, r3.z
mov r8.y, r3.w
texld r15, r8, s0
texld r16, r4, s0
mov r8.x, r4.z
mov r8.y, r4.w
texld r17, r8, s0
texld r18, r5, s0
mov r8.x, r5.z
mov r8.y, r5.w
texld r19, r8, s0
texld r20, r6, s0
mov r8.x, r6.z
mov r8.y, r6.w
texld r21, r8, s0
texld r22, r7, s0
add r7.z, r8.w, c4.x
cmp r7.w, r7.z, c3.y, c3.x
cmp r8.x, r7.z, c3.y, c3.y
cmp r8.y, r7.z, r8.w, r9.w
cmp r0.z, r7.z, t0.x, r0.z
cmp r0.w, r7.z, t0.y, r0.w
add r8.z, r9.w, c7.w
cmp r8.z, r8.z, c3.z, c3.y
cmp r7.z, r7.z, c3.z, r8.z
cmp r7.w, -r7.z, r7.w, c8.x
cmp r8.x, -r7.z, r8.x, c3.x
cmp r8.y, -r7.z, r8.y, r10.w
cmp r8.z, -r7.z, r8.w, r9.w
cmp r0.z, -r7.z, r0.z, r1.x
cmp r0.w, -r7.z, r0.w, r1.y
add r8.w, r10.w, c8.y
cmp r7.z, r8.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c8.z
cmp r1.x, -r7.z, r8.x, c8.x
cmp r1.y, -r7.z, r8.y, r11.w
cmp r11.x, -r7.z, r8.z, r10.w
cmp r0.zw, -r7.z, r0, r1
add r1.z, r11.w, c8.w
cmp r7.z, r1.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c9.x
cmp r11.y, -r7.z, r1.x, c8.z
cmp r11.z, -r7.z, r1.y, r12.w
cmp r11.x, -r7.z, r11.x, r11.w
cmp r0.z, -r7.z, r0.z, r2.x
cmp r0.w, -r7.z, r0.w, r2.y
add r11.w, r12.w, c9.y
cmp r7.z, r11.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c9.z
cmp r2.x, -r7.z, r11.y, c9.x
cmp r2.y, -r7.z, r11.z, r13.w
cmp r13.x, -r7.z, r11.x, r12.w
cmp r0.zw, -r7.z, r0, r2
add r2.z, r13.w, c9.w
cmp r7.z, r2.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c10.x
cmp r13.y, -r7.z, r2.x, c9.z
cmp r13.z, -r7.z, r2.y, r14.w
cmp r13.x, -r7.z, r13.x, r13.w
cmp r0.z, -r7.z, r0.z, r3.x
cmp r0.w, -r7.z, r0.w, r3.y
add r13.w, r14.w, c10.y
cmp r7.z, r13.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c10.z
cmp r3.x, -r7.z, r13.y, c10.x
cmp r3.y, -r7.z, r13.z, r15.w
cmp r15.x, -r7.z, r13.x, r14.w
cmp r0.zw, -r7.z, r0, r3
add r3.z, r15.w, c10.w
cmp r7.z, r3.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c11.x
cmp r15.y, -r7.z, r3.x, c10.z
cmp r15.z, -r7.z, r3.y, r16.w
cmp r15.x, -r7.z, r15.x, r15.w
cmp r0.z, -r7.z, r0.z, r4.x
cmp r0.w, -r7.z, r0.w, r4.y
add r15.w, r16.w, c11.y
cmp r7.z, r15.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c11.z
cmp r4.x, -r7.z, r15.y, c11.x
cmp r4.y, -r7.z, r15.z, r17.w
cmp r17.x, -r7.z, r15.x, r16.w
cmp r0.zw, -r7.z, r0, r4
add r4.z, r17.w, c11.w
cmp r7.z, r4.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c12.x
cmp r17.y, -r7.z, r4.x, c11.z
cmp r17.z, -r7.z, r4.y, r18.w
cmp r17.x, -r7.z, r17.x, r17.w
cmp r0.z, -r7.z, r0.z, r5.x
cmp r0.w, -r7.z, r0.w, r5.y
add r17.w, r18.w, c12.y
cmp r7.z, r17.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c12.z
cmp r5.x, -r7.z, r17.y, c12.x
cmp r5.y, -r7.z, r17.z, r19.w
cmp r19.x, -r7.z, r17.x, r18.w
cmp r0.zw, -r7.z, r0, r5
add r5.z, r19.w, c12.w
cmp r7.z, r5.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c13.x
cmp r19.y, -r7.z, r5.x, c12.z
cmp r19.z, -r7.z, r5.y, r20.w
cmp r19.x, -r7.z, r19.x, r19.w
cmp r0.z, -r7.z, r0.z, r6.x
cmp r0.w, -r7.z, r0.w, r6.y
add r19.w, r20.w, c13.y
cmp r7.z, r19.w, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c13.z
cmp r6.x, -r7.z, r19.y, c13.x
cmp r6.y, -r7.z, r19.z, r21.w
cmp r21.x, -r7.z, r19.x, r20.w
cmp r0.zw, -r7.z, r0, r6
add r6.z, r21.w, c13.w
cmp r7.z, r6.z, c3.z, r7.z
cmp r7.w, -r7.z, r7.w, c14.x
cmp r21.y, -r7.z, r6.x, c13.z
cmp r21.z, -r7.z, r6.y, r22.w
cmp r21.x, -r7.z, r21.x, r21.w
cmp r0.z, -r7.z, r0.z, r7.x
cmp r0.w, -r7.z, r0.w, r7.y
add r21.w, r22.w, c14.y
cmp r21.w, r21.w, c3.z, r7.z
mad r7.xy, r0, c14.z, t0
texld r1, r7, s0
cmp r7.z, -r21.w, r7.w, c14.w
cmp r7.w, -r21.w, r21.y, c14.x
cmp r21.y, -r21.w, r21.z, r1.w
cmp r21.x, -r21.w, r21.x, r22.w
cmp r0.z, -r21.w, r0.z, r7.x
cmp r0.w, -r21.w, r0.w, r7.y
add r21.z, r1.w, c15.x
cmp r7.x, r21.z, c3.z, r21.w
mad r21.z, r0.x, c15.y, t0.x
mad r21.w, r0.y, c15.y, t0.y
mov r1.x, r21.z
mov r1.y, r21.w
texld r2, r1, s0
cmp r7.y, -r7.x, r7.z, c15.z
cmp r7.z, -r7.x, r7.w, c14.w
cmp r7.w, -r7.x, r21.y, r2.w
cmp r21.x, -r7.x, r21.x, r1.w
cmp r0.zw, -r7.x, r0, r21
add r2.x, r2.w, c15.w
cmp r7.x, r2.x, c3.z, r7.x
mad r2.xy, r0, c16.x, t0
texld r1, r2, s0
cmp r2.z, -r7.x, r7.y, c16.y
cmp r7.y, -r7.x, r7.z, c15.z
cmp r7.z, -r7.x, r7.w, r1.w
cmp r2.w, -r7.x, r21.x, r2.w
cmp r0.z, -r7.x, r0.z, r2.x
cmp r0.w, -r7.x, r0.w, r2.y
add r7.w, r1.w, c16.z
cmp r2.x, r7.w, c3.z, r7.x
mad r7.x, r0.x, c16.w, t0.x
mad r7.w, r0.y, c16.w, t0.y
mov r1.x, r7.x
mov r1.y, r7.w
texld r3, r1, s0
cmp r2.y, -r2.x, r2.z, c17.x
cmp r2.z, -r2.x, r7.y, c16.y
cmp r7.y, -r2.x, r7.z, r3.w
cmp r2.w, -r2.x, r2.w, r1.w
cmp r0.zw, -r2.x, r0, r7.yzxw
add r3.x, r3.w, c17.y
cmp r2.x, r3.x, c3.z, r2.x
mad r3.xy, r0, c17.z, t0
texld r1, r3, s0
cmp r2.y, -r2.x, r2.y, c17.w
cmp r2.z, -r2.x, r2.z, c17.x
cmp r3.z, -r2.x, r7.y, r1.w
cmp r2.w, -r2.x, r2.w, r3.w
cmp r0.z, -r2.x, r0.z, r3.x
cmp r0.w, -r2.x, r0.w, r3.y
add r1.x, r1.w, c18.x
cmp r2.x, r1.x, c3.z, r2.x
mad r1.xy, r0, c18.y, t0
texld r4, r1, s0
cmp r1.z, -r2.x, r2.y, c18.z
cmp r2.y, -r2.x, r2.z, c17.w
cmp r2.z, -r2.x, r3.z, r4.w
cmp r1.w, -r2.x, r2.w, r1.w
cmp r0.z, -r2.x, r0.z, r1.x
cmp r0.w, -r2.x, r0.w, r1.y
add r2.w, r4.w, c18.w
cmp r1.x, r2.w, c3.z, r2.x
mad r2.x, r0.x, c19.x, t0.x
mad r2.w, r0.y, c19.x, t0.y
mov r4.x, r2.x
mov r4.y, r2.w
texld r3, r4, s0
cmp r1.y, -r1.x, r1.z, c19.y
cmp r1.z, -r1.x, r2.y, c18.z
cmp r2.y, -r1.x, r2.z, r3.w
cmp r1.w, -r1.x, r1.w, r4.w
cmp r0.zw, -r1.x, r0, r2.yzxw
add r2.x, r3.w, c19.z
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c19.w, t0.x
mad r2.z, r0.y, c19.w, t0.y
mov r3.x, r2.x
mov r3.y, r2.z
texld r4, r3, s0
cmp r1.y, -r1.x, r1.y, c20.x
cmp r1.z, -r1.x, r1.z, c19.y
cmp r2.y, -r1.x, r2.y, r4.w
cmp r1.w, -r1.x, r1.w, r3.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r2.x, r4.w, c20.y
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c20.z, t0.x
mad r2.z, r0.y, c20.z, t0.y
mov r4.x, r2.x
mov r4.y, r2.z
texld r3, r4, s0
cmp r1.y, -r1.x, r1.y, c20.w
cmp r1.z, -r1.x, r1.z, c20.x
cmp r2.y, -r1.x, r2.y, r3.w
cmp r1.w, -r1.x, r1.w, r4.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r2.x, r3.w, c21.x
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c21.y, t0.x
mad r2.z, r0.y, c21.y, t0.y
mov r3.x, r2.x
mov r3.y, r2.z
texld r4, r3, s0
cmp r1.y, -r1.x, r1.y, c21.z
cmp r1.z, -r1.x, r1.z, c20.w
cmp r2.y, -r1.x, r2.y, r4.w
cmp r1.w, -r1.x, r1.w, r3.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r2.x, r4.w, c21.w
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c22.x, t0.x
mad r2.z, r0.y, c22.x, t0.y
mov r4.x, r2.x
mov r4.y, r2.z
texld r3, r4, s0
cmp r1.y, -r1.x, r1.y, c22.y
cmp r1.z, -r1.x, r1.z, c21.z
cmp r2.y, -r1.x, r2.y, r3.w
cmp r1.w, -r1.x, r1.w, r4.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r2.x, r3.w, c22.z
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c22.w, t0.x
mad r2.z, r0.y, c22.w, t0.y
mov r3.x, r2.x
mov r3.y, r2.z
texld r4, r3, s0
cmp r1.y, -r1.x, r1.y, c23.x
cmp r1.z, -r1.x, r1.z, c22.y
cmp r2.y, -r1.x, r2.y, r4.w
cmp r1.w, -r1.x, r1.w, r3.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r2.x, r4.w, c23.y
cmp r1.x, r2.x, c3.z, r1.x
mad r2.x, r0.x, c23.z, t0.x
mad r2.z, r0.y, c23.z, t0.y
mov r4.x, r2.x
mov r4.y, r2.z
texld r3, r4, s0
cmp r1.y, -r1.x, r1.y, c23.w
cmp r1.z, -r1.x, r1.z, c23.x
cmp r2.y, -r1.x, r2.y, r3.w
cmp r1.w, -r1.x, r1.w, r4.w
cmp r0.z, -r1.x, r0.z, r2.x
cmp r0.w, -r1.x, r0.w, r2.z
add r1.x, r1.z, -r1.w
add r1.y, r1.y, -r2.y
add r1.y, r1.x, -r1.y
rcp r1.z, r1.y
mul r1.x, r1.x, r1.z
mul r1.y, r1.y, r1.y
cmp r1.x, -r1.y, c3.z, r1.x
add r1.x, c3.y, -r1.x
mad r0.x, r0.x, r1.x, r0.z
mad r0.y, r0.y, r1.x, r0.w
texld r1, r0, s0
mad r1.xyz, r1, c4.y, c4.x
nrm r2.xyz, r1
texld r0, r0, s1
nrm r1.xyz, t2
dp3 r1.x, r2, r1
max r1.x, r1.x, c3.z
mov r2.x, c2.x
mad r1.xyz, c1, r1.x, r2.x
mul r1.xyz, r0, r1
mov r1.w, r0.w
mov oC0, r1
// smcheck: 274 slots (30 texture, 244 arithmetic)
// emit_asm: 68 legalisation slots not in that count (35 swizzle split, 32 texld coordinate, 1 vec of a computed value)

