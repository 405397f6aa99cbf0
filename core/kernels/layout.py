"""Column layout of the flat arrays that the kernels read and write.

Spheres and lights are packed once per scene (core/pack.py); the recorder's rows are
read back by core/inspect.py. Integers (kinds, codes) are stored as floats.
"""
# spheres[k, :]
CX, CY, CZ, RADIUS, OR, OG, OB, KA, KD, KS, N, KT, ETA, KR = range(14)
SPHERE_W = 14

# lights[i, :]
PX, PY, PZ, IR, IG, IB = range(6)
LIGHT_W = 6

# intersection methods and precisions
ROBUST, NAIVE = 0, 1
FLOAT64, FLOAT32 = 0, 1

# ray kinds
PRIMARY, REFRACTED, TIR, MIRROR = 0, 1, 2, 3

# why a child ray was not traced (0: it was traced)
TRACED, NOT_NEEDED, MAX_TRACE_LEVEL, ADC_BAILOUT = 0, 1, 2, 3

# a light's verdict at a hit point
REACHES, FACES_AWAY, BLOCKED, LIGHT_AT_Q, NOT_NEEDED_LIGHT = 0, 1, 2, 3, 4

# stack[top, :] : a ray waiting to be traced
S_O, S_D, S_W, S_DEPTH, S_KIND, S_PARENT, S_BRANCH = 0, 3, 6, 7, 8, 9, 10
STACK_W = 11

# rec[m, :] : one traced ray (the recorder, used only for inspection)
R_KIND, R_DEPTH, R_PARENT, R_W = 0, 1, 2, 3
R_O, R_D = 4, 7
R_SPHERE, R_T, R_Q, R_N0, R_N, R_INSIDE = 10, 11, 12, 15, 18, 21
R_AMBIENT, R_LOCAL = 22, 25
R_T_STOP, R_M_STOP = 28, 29
R_ETA, R_MU, R_COS_I, R_K = 30, 31, 32, 33
RAY_W = 34

# rec_lights[m, :] : one light at one hit
L_RAY, L_LIGHT, L_L, L_NDOTL, L_R, L_RDOTV, L_STATUS, L_BLOCKER = 0, 1, 2, 5, 6, 9, 10, 11
L_DIFFUSE, L_SPECULAR, L_ORIGIN, L_DIST = 12, 15, 18, 21
LREC_W = 22

# aux[a, :] : a sample's terms for the teaching views (rows; columns are r, g, b)
A_AMBIENT, A_DIFFUSE, A_SPECULAR, A_TRANSMITTED, A_MIRROR, A_BACKGROUND = 0, 1, 2, 3, 4, 5
A_NORMAL = 6        # N at the primary hit (0 on a miss)
A_INFO = 7          # (lights reaching the primary hit, deepest depth traced, primary hit: 1 or 0)
A_LIGHTS = 8        # row A_LIGHTS + i: light i's diffuse + specular over the whole tree

# hit0[:, m] : the primary hit of sample m of a row, found by the row pass (primary.py)
H_K, H_T, H_Q, H_N0, H_N, H_INSIDE = 0, 1, 2, 5, 8, 11
HIT_W = 12

# light0[i, :, m] : light i at that hit
G_L, G_DIST, G_NDOTL = 0, 3, 4
LIGHT0_W = 5
