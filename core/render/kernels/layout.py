"""Column layout of the flat arrays that the kernels read and write.

Spheres and lights are packed once per scene (core/pack.py); the recorder's rows are
read back by core/inspect.py. Integers (kinds, codes) are stored as floats. Every table's columns are computed here, once,
from its fields' names and widths, so no other file needs to write a column number.
"""


def columns(*widths):
    """The first column of each field of the given widths, in order, then the table's width."""
    starts = [sum(widths[:i]) for i in range(len(widths))]
    return (*starts, sum(widths))


# spheres[k, :]:  C (3), r, O (3), ka, kd, ks, n, kt, eta, kr
CX, RADIUS, OR, KA, KD, KS, N, KT, ETA, KR, SPHERE_W = columns(3, 1, 3, 1, 1, 1, 1, 1, 1, 1)
CY, CZ, OG, OB = CX + 1, CX + 2, OR + 1, OR + 2

# lights[i, :]:  P (3), Ip (3)
PX, IR, LIGHT_W = columns(3, 3)
PY, PZ, IG, IB = PX + 1, PX + 2, IR + 1, IR + 2

# intersection methods and precisions
ROBUST, NAIVE = 0, 1
FLOAT64, FLOAT32 = 0, 1

# ray kinds
PRIMARY, REFRACTED, TIR, MIRROR = 0, 1, 2, 3

# why a child ray was not traced (0: it was traced)
TRACED, NOT_NEEDED, MAX_TRACE_LEVEL, ADC_BAILOUT = 0, 1, 2, 3

# a light's verdict at a hit point
REACHES, FACES_AWAY, BLOCKED, LIGHT_AT_Q, NOT_NEEDED_LIGHT = 0, 1, 2, 3, 4

# stack[top, :] : a ray waiting to be traced: o (3), d (3), w, depth, kind, parent, branch
S_O, S_D, S_W, S_DEPTH, S_KIND, S_PARENT, S_BRANCH, STACK_W = columns(3, 3, 1, 1, 1, 1, 1)

# rec[m, :] : one traced ray (the recorder, used only for inspection)
(R_KIND, R_DEPTH, R_PARENT, R_W, R_O, R_D,
 R_SPHERE, R_T, R_Q, R_N0, R_N, R_INSIDE,
 R_AMBIENT, R_LOCAL, R_T_STOP, R_M_STOP,
 R_ETA, R_MU, R_COS_I, R_K, RAY_W) = columns(1, 1, 1, 1, 3, 3,
                                             1, 1, 3, 3, 3, 1,
                                             3, 3, 1, 1,
                                             1, 1, 1, 1)

# rec_lights[m, :] : one light at one hit
(L_RAY, L_LIGHT, L_L, L_NDOTL, L_R, L_RDOTV, L_STATUS, L_BLOCKER,
 L_DIFFUSE, L_SPECULAR, L_ORIGIN, L_DIST, LREC_W) = columns(1, 1, 3, 1, 3, 1, 1, 1,
                                                            3, 3, 3, 1)

# aux[a, :] : a sample's terms for the teaching views (rows; columns are r, g, b)
A_AMBIENT, A_DIFFUSE, A_SPECULAR, A_TRANSMITTED, A_MIRROR, A_BACKGROUND = 0, 1, 2, 3, 4, 5
A_NORMAL = 6        # N at the primary hit (0 on a miss)
A_INFO = 7          # (lights reaching the primary hit, deepest depth traced, primary hit: 1 or 0)
INFO_LIT, INFO_DEPTH, INFO_HIT = 0, 1, 2        # the columns of row A_INFO
A_SHADE = 8         # at the primary hit: (lights blocked by a sphere, lights facing away N·L <= 0, 0)
SHADE_BLOCKED, SHADE_AWAY = 0, 1                 # the columns of row A_SHADE
A_LIGHTS = 9        # row A_LIGHTS + i: light i's diffuse + specular over the whole tree

# hit0[:, m] : the primary hit of sample m of a row, found by the row pass (primary.py), the radius
# of its sphere and whether lights matter there (kd or ks > 0): read in rows by the shadow pass,
# where a gather by sphere index kept the loop scalar
H_K, H_T, H_Q, H_N0, H_N, H_INSIDE, H_R, H_SHADED, HIT_W = columns(1, 1, 3, 3, 3, 1, 1, 1)

# light0[i, :, m] : light i at that hit: L, |P - Q|, N·L, and a sphere that blocks it or -1 (shadow.py)
G_L, G_DIST, G_NDOTL, G_BLOCKER, LIGHT0_W = columns(3, 1, 1, 1)
NOT_SEARCHED = -2   # G_BLOCKER where no shadow pass ran: trace_sample() asks occluder()

# rays[:, c] : the c-th shadow ray of a row cast to one light (shadow.py): origin (3), direction
# (3), dist (-1: not cast after all), the column j of the hit it leaves, and while the rays are
# set up, the hit's Q, N and radius. Only the hits that cast a ray get a column, in the row's
# order, so that a packet (packets.py) is neighbouring rays however many samples see the sky
# between them. Its loops index the columns with unsigned integers, so that their loads are
# contiguous vectors (with a signed index numba wraps negative ones around, and LLVM gathered
# the loads one by one).
SO, SD, SDIST, SJ, SQ, SN, SR, SHADOW_W = columns(3, 3, 1, 1, 3, 3, 1)
