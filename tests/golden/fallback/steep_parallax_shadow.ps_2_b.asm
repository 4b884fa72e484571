ps_2_x
// bumpScale c0
// lightColor c1
// ambient c2
// normalBumpMap s0
// colorMap s1
def c3, -1, 2, 0, 1
def c4, 48, 0.002083331346511841, -0.9979171752929688, 0.022916555404663086
def c5, -0.977081298828125, 0.04374980926513672, -0.9562530517578125, 0.06458282470703125
def c6, -0.9354171752929688, 0.08541584014892578, -0.914581298828125, 0.10624885559082031
def c7, -0.8937530517578125, 0.12708282470703125, -0.8729171752929688, 0.1479167938232422
def c8, -0.852081298828125, 0.16875076293945312, -0.8312530517578125, 0.18958473205566406
def c9, -0.8104171752929688, 0.210418701171875, -0.789581298828125, 0.23125267028808594
def c10, -0.7687454223632812, 0.2520866394042969, -0.7479095458984375, 0.272918701171875
def c11, -0.727081298828125, 0.2937507629394531, -0.7062530517578125, 0.31458282470703125
def c12, -0.6854171752929688, 0.3354148864746094, -0.664581298828125, 0.3562469482421875
def c13, -0.6437530517578125, 0.3770790100097656, -0.6229248046875, 0.39791107177734375
def c14, -0.6020889282226562, 0.4187431335449219, -0.5812530517578125, 0.4395751953125
def c15, -0.5604248046875, 0.4604072570800781, -0.5395965576171875, 0.48123931884765625
def c16, -0.5187606811523438, 0.5020751953125, -0.4979248046875, 0.5229110717773438
def c17, -0.47708892822265625, 0.5437469482421875, -0.4562530517578125, 0.5645828247070312
def c18, -0.43541717529296875, 0.585418701171875, -0.414581298828125, 0.6062545776367188
def c19, -0.39374542236328125, 0.6270904541015625, -0.3729095458984375, 0.6479263305664062
def c20, -0.35207366943359375, 0.66876220703125, -0.33123779296875, 0.6895980834960938
def c21, -0.31040191650390625, 0.7104339599609375, -0.2895660400390625, 0.7312698364257812
def c22, -0.26873016357421875, 0.752105712890625, -0.247894287109375, 0.7729415893554688
def c23, -0.22705841064453125, 0.7937774658203125, -0.2062225341796875, 0.8146133422851562
def c24, -0.18538665771484375, 0.83544921875, -0.16455078125, 0.8562850952148438
def c25, -0.14371490478515625, 0.8771209716796875, -0.1228790283203125, 0.8979568481445312
def c26, -0.10204315185546875, 0.918792724609375, -0.081207275390625, 0.9396286010742188
def c27, -0.06037139892578125, 0.9604644775390625, -0.0395355224609375, 0.9813003540039062
def c28, -0.01869964599609375, 1.00213623046875, 0, 0
dcl t0.xy
dcl t1.xyz
dcl t2.xyz
dcl_2d s0
dcl_2d s1
nrm r0.xyz, t1
mul r1.xy, r0, c0.x
rcp r1.z, r0.z
mad r0.xy, -r1, r1.z, t0
texld r1, t0, s0
texld r2, r0, s0
nrm r3.xyz, t2
add r3.w, r1.w, c3.x
cmp r0.xy, r3.w, t0, r0
mul r0.z, r3.x, c0.x
mul r0.w, r3.y, c0.x
mul r4.x, r3.z, c4.x
rcp r4.x, r4.x
mad r4.y, r0.z, r4.x, r0.x
mad r4.z, r0.w, r4.x, r0.y
mad r5.x, r0.z, r4.x, r4.y
mad r5.y, r0.w, r4.x, r4.z
mad r5.z, r0.z, r4.x, r5.x
mad r5.w, r0.w, r4.x, r5.y
mad r6.x, r0.z, r4.x, r5.z
mad r6.y, r0.w, r4.x, r5.w
mad r6.z, r0.z, r4.x, r6.x
mad r6.w, r0.w, r4.x, r6.y
mad r7.x, r0.z, r4.x, r6.z
mad r7.y, r0.w, r4.x, r6.w
mad r7.z, r0.z, r4.x, r7.x
mad r7.w, r0.w, r4.x, r7.y
mad r8.x, r0.z, r4.x, r7.z
mad r8.y, r0.w, r4.x, r7.w
mad r8.z, r0.z, r4.x, r8.x
mad r8.w, r0.w, r4.x, r8.y
mad r9.x, r0.z, r4.x, r8.z
mad r9.y, r0.w, r4.x, r8.w
mad r9.z, r0.z, r4.x, r9.x
mad r9.w, r0.w, r4.x, r9.y
mad r10.x, r0.z, r4.x, r9.z
mad r10.y, r0.w, r4.x, r9.w
mad r10.z, r0.z, r4.x, r10.x
mad r10.w, r0.w, r4.x, r10.y
mad r11.x, r0.z, r4.x, r10.z
mad r11.y, r0.w, r4.x, r10.w
mad r11.z, r0.z, r4.x, r11.x
mad r11.w, r0.w, r4.x, r11.y
mad r12.x, r0.z, r4.x, r11.z
mad r12.y, r0.w, r4.x, r11.w
mad r12.z, r0.z, r4.x, r12.x
mad r12.w, r0.w, r4.x, r12.y
mad r13.x, r0.z, r4.x, r12.z
mad r13.y, r0.w, r4.x, r12.w
mad r13.z, r0.z, r4.x, r13.x
mad r13.w, r0.w, r4.x, r13.y
mad r14.x, r0.z, r4.x, r13.z
mad r14.y, r0.w, r4.x, r13.w
mad r14.z, r0.z, r4.x, r14.x
mad r14.w, r0.w, r4.x, r14.y
mad r15.x, r0.z, r4.x, r14.z
mad r15.y, r0.w, r4.x, r14.w
mad r15.z, r0.z, r4.x, r15.x
mad r15.w, r0.w, r4.x, r15.y
mad r16.x, r0.z, r4.x, r15.z
mad r16.y, r0.w, r4.x, r15.w
texld r17, r0, s1
mov r0.xy, r4.yzxw
texld r18, r0, s0
texld r19, r5, s0
mov r0.x, r5.z
mov r0.y, r5.w
texld r5, r0, s0
texld r20, r6, s0
mov r0.x, r6.z
mov r0.y, r6.w
texld r6, r0, s0
texld r21, r7, s0
mov r0.x, r7.z
mov r0.y, r7.w
texld r7, r0, s0
texld r22, r8, s0
mov r0.x, r8.z
mov r0.y, r8.w
texld r8, r0, s0
texld r23, r9, s0
mov r0.x, r9.z
mov r0.y, r9.w
texld r9, r0, s0
texld r24, r10, s0
mov r0.x, r10.z
mov r0.y, r10.w
texld r10, r0, s0
texld r25, r11, s0
mov r0.x, r11.z
mov r0.y, r11.w
texld r11, r0, s0
texld r26, r12, s0
mov r0.x, r12.z
mov r0.y, r12.w
texld r12, r0, s0
texld r27, r13, s0
mov r0.x, r13.z
mov r0.y, r13.w
texld r13, r0, s0
texld r28, r14, s0
mov r0.x, r14.z
mov r0.y, r14.w
texld r14, r0, s0
texld r29, r15, s0
mov r0.x, r15.z
mov r0.y, r15.w
texld r15, r0, s0
texld r30, r16, s0
cmp r1, r3.w, r1, r2
mad r4.yz, r1.zxyw, c3.y, c3.x
mad r4.w, r1.z, c3.y, c3.x
mov r2.xy, r4.yzxw
mov r2.z, r4.w
nrm r5.xyz, r2
dp3 r0.x, r5, r3
max r0.x, r0.x, c3.z
add r0.y, r1.w, c4.y
add r16.z, r1.w, -r0.y
add r16.w, r1.w, c4.z
cmp r16.w, r16.w, c3.z, c3.w
cmp r16.z, r16.z, c3.z, r16.w
add r16.w, r1.w, c4.w
cmp r0.y, -r16.z, r0.y, r16.w
cmp r4.y, -r16.z, r1.w, r18.w
add r16.w, r18.w, -r16.w
add r4.z, r1.w, c5.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r16.w, r16.w, c3.z, r4.z
mul r4.z, r16.z, r16.w
add r4.w, r1.w, c5.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r19.w
add r4.w, r19.w, -r4.w
add r16.z, r1.w, c5.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c5.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r5.w
add r4.w, r5.w, -r4.w
add r16.z, r1.w, c6.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c6.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r20.w
add r4.w, r20.w, -r4.w
add r16.z, r1.w, c6.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c6.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r6.w
add r4.w, r6.w, -r4.w
add r16.z, r1.w, c7.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c7.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r21.w
add r4.w, r21.w, -r4.w
add r16.z, r1.w, c7.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c7.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r7.w
add r4.w, r7.w, -r4.w
add r16.z, r1.w, c8.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c8.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r22.w
add r4.w, r22.w, -r4.w
add r16.z, r1.w, c8.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c8.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r8.w
add r4.w, r8.w, -r4.w
add r16.z, r1.w, c9.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c9.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r23.w
add r4.w, r23.w, -r4.w
add r16.z, r1.w, c9.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c9.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r9.w
add r4.w, r9.w, -r4.w
add r16.z, r1.w, c10.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c10.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r24.w
add r4.w, r24.w, -r4.w
add r16.z, r1.w, c10.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c10.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r10.w
add r4.w, r10.w, -r4.w
add r16.z, r1.w, c11.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c11.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r25.w
add r4.w, r25.w, -r4.w
add r16.z, r1.w, c11.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c11.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r11.w
add r4.w, r11.w, -r4.w
add r16.z, r1.w, c12.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c12.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r26.w
add r4.w, r26.w, -r4.w
add r16.z, r1.w, c12.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c12.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r12.w
add r4.w, r12.w, -r4.w
add r16.z, r1.w, c13.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c13.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r27.w
add r4.w, r27.w, -r4.w
add r16.z, r1.w, c13.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c13.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r13.w
add r4.w, r13.w, -r4.w
add r16.z, r1.w, c14.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c14.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r28.w
add r4.w, r28.w, -r4.w
add r16.z, r1.w, c14.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c14.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r14.w
add r4.w, r14.w, -r4.w
add r16.z, r1.w, c15.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c15.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r29.w
add r4.w, r29.w, -r4.w
add r16.z, r1.w, c15.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c15.w
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r15.w
add r4.w, r15.w, -r4.w
add r16.z, r1.w, c16.x
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c16.y
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r30.w
add r4.w, r30.w, -r4.w
add r16.z, r1.w, c16.z
cmp r16.z, r16.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r16.z
mul r4.z, r4.z, r4.w
add r4.w, r1.w, c16.w
mad r2.x, r0.z, r4.x, r16.x
mad r2.y, r0.w, r4.x, r16.y
texld r3, r2, s0
cmp r0.y, -r4.z, r0.y, r4.w
cmp r4.y, -r4.z, r4.y, r3.w
add r4.w, r3.w, -r4.w
add r2.z, r1.w, c17.x
cmp r2.z, r2.z, c3.z, c3.w
cmp r4.w, r4.w, c3.z, r2.z
mul r2.z, r4.z, r4.w
add r2.w, r1.w, c17.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c17.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c17.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c18.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c18.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c18.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c18.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c19.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c19.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c19.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c19.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c20.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c20.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c20.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c20.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c21.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c21.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c21.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c21.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c22.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c22.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c22.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c22.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c23.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c23.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c23.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c23.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c24.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c24.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c24.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c24.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c25.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c25.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c25.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c25.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c26.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c26.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c26.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c26.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c27.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c27.y
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r3, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r3.x, -r2.z, r4.y, r3.w
add r2.w, r3.w, -r2.w
add r3.y, r1.w, c27.z
cmp r3.y, r3.y, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r3.y
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c27.w
mad r2.x, r0.z, r4.x, r2.x
mad r2.y, r0.w, r4.x, r2.y
texld r5, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r4.y, -r2.z, r3.x, r5.w
add r2.w, r5.w, -r2.w
add r4.z, r1.w, c28.x
cmp r4.z, r4.z, c3.z, c3.w
cmp r2.w, r2.w, c3.z, r4.z
mul r2.z, r2.z, r2.w
add r2.w, r1.w, c28.y
mad r0.z, r0.z, r4.x, r2.x
mad r0.w, r0.w, r4.x, r2.y
mov r2.x, r0.z
mov r2.y, r0.w
texld r1, r2, s0
cmp r0.y, -r2.z, r0.y, r2.w
cmp r0.z, -r2.z, r4.y, r1.w
add r0.y, r0.z, -r0.y
cmp r0.y, r0.y, c3.z, c3.w
cmp r0.y, -r0.x, c3.z, r0.y
mul r0.z, c1.y, r0.x
mul r0.w, c1.z, r0.x
mul r0.x, c1.x, r0.x
mov r1.x, r0.x
mov r1.y, r0.z
mov r1.z, r0.w
mov r2.xyz, r0.y
mad r0.xyz, r1, r2, c2.x
mul r0.xyz, r17, r0
mov r0.w, r17.w
mov oC0, r0
// smcheck: 511 slots (51 texture, 460 arithmetic)
// emit_asm: 84 legalisation slots not in that count (2 nrm operand, 4 swizzle cycle, 52 swizzle split, 25 texld coordinate, 1 vec of a computed value)

