"""The scene language's tokens and its spheres read in compiled code, for large scenes.

scan() splits the text's bytes into tokens exactly as lexer.py's pattern does (blanks and
comments, then a number, a word, a punctuation mark) and parses each number exactly: Clinger's
fast path (at most 2^53 as an integer and a power of ten up to 1e22: one correctly rounded
operation), or for up to 18 digits over 10^1..10^19 (repr's 17 digits) a quotient checked in
128-bit integers; the rest (more digits, an exponent beyond these) flagged for Python's float(). read_spheres() reads a run of
`sphere` statements from the tokens into the packed sphere layout (kernels/layout.py) with the
offsets of every part. Neither raises: anything they do not accept (a bad character, a wrong
token, a value out of range) stops them, and the caller (fast_reader.py) then reads the text
with reader.py, which gives the error with its file:line:col as it always has.
"""
import math

import numpy as np
from numba import njit

from rayscope.core.numba_loads import quick_loads

quick_loads()              # the scanners loaded from numba's cache without its registries' refresh

NUMBER, WORD, PUNCT = 0, 1, 2
SLOW = 1                 # flags[t]: the number needs Python's float()

# The words read_spheres() knows, in this order (fast_reader.WORDS spells them)
W_SPHERE, W_COLOR, W_RGB, W_FINISH = 0, 1, 2, 3
W_FIELDS = 4             # then the finish fields, in the order of spans' finish slots
# spans[k, slot]: (start, end) of each part of sphere k, -1 where absent
S_SPHERE, S_CENTER, S_C0, S_RADIUS, S_COLOR, S_RGB, S_R0, S_FINISH, S_F0 = 0, 1, 2, 5, 6, 7, 8, 11, 12
SLOTS = S_F0 + 7

_POW10 = np.array([10.0 ** k for k in range(23)])
_POW10_INT = np.array([10 ** k for k in range(20)], np.uint64)      # 10^19 < 2^64
_M32 = np.uint64(0xFFFFFFFF)


@njit(cache=True, inline="always")
def _mul(a, b):
    """The 128-bit product of two uint64, as (high, low)."""
    a0, a1, b0, b1 = a & _M32, a >> np.uint64(32), b & _M32, b >> np.uint64(32)
    p00, p01, p10, p11 = a0 * b0, a0 * b1, a1 * b0, a1 * b1
    mid = (p00 >> np.uint64(32)) + (p01 & _M32) + (p10 & _M32)
    return p11 + (p01 >> np.uint64(32)) + (p10 >> np.uint64(32)) + (mid >> np.uint64(32)), \
        (p00 & _M32) | (mid << np.uint64(32))


@njit(cache=True, inline="always")
def _nearest(a_hi, a_lo, M, P):
    """Whether M·2^E is m / 10^k correctly rounded, a = m·2^-E and P = 10^k: |a - M·P| < P / 2 in
    exact 128-bit integers (a tie: M even)."""
    b_hi, b_lo = _mul(M, P)
    if a_hi > b_hi or (a_hi == b_hi and a_lo >= b_lo):
        d_hi, d_lo = a_hi - b_hi - np.uint64(a_lo < b_lo), a_lo - b_lo
    else:
        d_hi, d_lo = b_hi - a_hi - np.uint64(b_lo < a_lo), b_lo - a_lo
    if d_hi != np.uint64(0) or d_lo >= np.uint64(1 << 62):
        return False
    twice = d_lo << np.uint64(1)
    return twice < P or (twice == P and M % np.uint64(2) == np.uint64(0))


@njit(cache=True)
def _exact(m, k):
    """(True, m / 10^k correctly rounded) for 2^53 < m < 10^18 and 1 <= k <= 19, or (False, 0) where
    that cannot be shown. The quotient in floats, q = M·2^E, rounds twice (float(m), then the
    division), so it may be an ulp or two off the correctly rounded one: M and its neighbours up to
    two ulps away are each checked exactly (_nearest), and the one that passes is the value (one in
    nine of repr's 17-digit coordinates is such a neighbour; without this they went to float())."""
    q = float(m) / _POW10[k]
    f, e = math.frexp(q)
    M = np.uint64(f * 9007199254740992.0)             # q = M·2^(e - 53), 2^52 <= M < 2^53
    s = 53 - e                                        # -E
    if M < np.uint64(4503599627370498) or M > np.uint64(9007199254740989) or s <= 0 or s >= 124:
        return False, 0.0                             # near a binade's edge: the ulps differ
    mu = np.uint64(m)
    if s >= 64:
        a_hi, a_lo = mu << np.uint64(s - 64), np.uint64(0)
    else:
        a_hi, a_lo = mu >> np.uint64(64 - s), mu << np.uint64(s)
    P = _POW10_INT[k]
    one, two = np.uint64(1), np.uint64(2)
    for candidate in (M, M - one, M + one, M - two, M + two):
        if _nearest(a_hi, a_lo, candidate, P):
            return True, math.ldexp(float(candidate), -s)
    return False, 0.0


@njit(cache=True, inline="always")
def _blank(c):
    return c == 32 or 9 <= c <= 13 or 28 <= c <= 31


@njit(cache=True, inline="always")
def _digit(c):
    return 48 <= c <= 57


@njit(cache=True, inline="always")
def _word_start(c):
    return 65 <= c <= 90 or 97 <= c <= 122 or c == 95


@njit(cache=True)
def scan(buf, words, word_len):
    """(count, kinds, starts, ends, ids, values, flags, bad): the tokens of the ASCII bytes `buf`.
    ids: a word's index in `words` (rows of bytes, word_len long), else -1; values: a number's
    value where flags is 0. bad: the offset where the text stops being tokens (-1: none)."""
    n = buf.shape[0]
    cap = n + 1                           # pages never written are never resident
    kinds = np.empty(cap, np.int8)
    starts = np.empty(cap, np.int32)
    ends = np.empty(cap, np.int32)
    ids = np.empty(cap, np.int16)
    values = np.empty(cap)
    flags = np.empty(cap, np.int8)
    count = 0
    i = 0
    while i < n:
        c = buf[i]
        if _blank(c):
            i += 1
            continue
        if c == 47 and i + 1 < n and buf[i + 1] == 47:          # // to the end of the line
            while i < n and buf[i] != 10:
                i += 1
            continue
        if c == 47 and i + 1 < n and buf[i + 1] == 42:          # /* ... */
            j = i + 2
            while j + 1 < n and not (buf[j] == 42 and buf[j + 1] == 47):
                j += 1
            if j + 1 >= n:
                return count, kinds, starts, ends, ids, values, flags, i
            i = j + 2
            continue
        start = i
        ids[count] = -1
        values[count] = 0.0
        flags[count] = 0
        if c == 43 or c == 45 or c == 46 or _digit(c):            # a number: [+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?
            j = i
            negative = False
            if c == 43 or c == 45:
                negative = c == 45
                j += 1
            mantissa, digits, exp10, lead = 0, 0, 0, True
            int_digits = 0
            while j < n and _digit(buf[j]):
                int_digits += 1
                d = buf[j] - 48
                if not (lead and d == 0):
                    lead = False
                    if digits < 18:             # (18 digits: below 2^63, no overflow)
                        mantissa = mantissa * 10 + d
                    else:
                        exp10 += 1
                    digits += 1
                j += 1
            frac_digits = 0
            if j < n and buf[j] == 46 and (int_digits > 0 or (j + 1 < n and _digit(buf[j + 1]))):
                j += 1
                while j < n and _digit(buf[j]):
                    frac_digits += 1
                    d = buf[j] - 48
                    if not (lead and d == 0):
                        lead = False
                        if digits < 18:             # (18 digits: below 2^63, no overflow)
                            mantissa = mantissa * 10 + d
                            exp10 -= 1
                        digits += 1
                    else:
                        exp10 -= 1
                    j += 1
            if int_digits == 0 and frac_digits == 0:             # '+', '-' or '.' alone
                return count, kinds, starts, ends, ids, values, flags, i
            if j < n and (buf[j] == 101 or buf[j] == 69):
                k = j + 1
                e_negative = False
                if k < n and (buf[k] == 43 or buf[k] == 45):
                    e_negative = buf[k] == 45
                    k += 1
                if k < n and _digit(buf[k]):
                    e, e_digits = 0, 0
                    while k < n and _digit(buf[k]):
                        if e_digits < 6:
                            e = e * 10 + (buf[k] - 48)
                        e_digits += 1
                        k += 1
                    if e_digits >= 6:
                        e = 999999
                    exp10 += -e if e_negative else e
                    j = k
            flag = 0
            value = 0.0
            if mantissa == 0 and digits == 0:
                value = 0.0
            elif digits <= 18 and mantissa <= 9007199254740992 and -22 <= exp10 <= 22:
                value = float(mantissa)
                if exp10 >= 0:
                    value *= _POW10[exp10]
                else:
                    value /= _POW10[-exp10]
            elif digits <= 18 and -19 <= exp10 < 0:        # a coordinate's 17 digits, as repr writes them
                ok, value = _exact(mantissa, -exp10)
                flag = 0 if ok else SLOW
            else:
                flag = SLOW
            kinds[count] = NUMBER
            values[count] = -value if negative else value
            flags[count] = flag
            i = j
        elif _word_start(c):
            j = i + 1
            while j < n and (_word_start(buf[j]) or _digit(buf[j])):
                j += 1
            kinds[count] = WORD
            for w in range(words.shape[0]):
                if word_len[w] == j - i:
                    same = True
                    for m in range(j - i):
                        if words[w, m] != buf[i + m]:
                            same = False
                            break
                    if same:
                        ids[count] = w
                        break
            i = j
        elif c == 123 or c == 125 or c == 60 or c == 62 or c == 44:
            kinds[count] = PUNCT
            i += 1
        else:
            return count, kinds, starts, ends, ids, values, flags, i
        starts[count] = start
        ends[count] = i
        count += 1
    return count, kinds, starts, ends, ids, values, flags, -1


@njit(cache=True, inline="always")
def _punct(buf, kinds, starts, t, ch):
    return kinds[t] == PUNCT and buf[starts[t]] == ch


@njit(cache=True)
def read_spheres(buf, kinds, starts, ends, ids, values, flags, t, count, out, spans, k):
    """Read `sphere` statements from token t on into out[k:], spans[k:] (SPHERE_W and SLOTS
    columns; the defaults already in place), as long as they read without a doubt. Returns
    (the token after the last sphere read, the spheres read)."""
    k0 = k
    while t < count and kinds[t] == WORD and ids[t] == W_SPHERE and k < out.shape[0]:
        s = t
        if t + 10 >= count or not _punct(buf, kinds, starts, t + 1, 123) or not _punct(buf, kinds, starts, t + 2, 60):
            break
        ok = True
        for a in range(3):                       # < x , y , z >
            v = t + 3 + 2 * a
            if kinds[v] != NUMBER or flags[v] != 0 or not _punct(buf, kinds, starts, v + 1, 44 if a < 2 else 62):
                ok = False
                break
            out[k, a] = values[v]
            spans[k, S_C0 + a, 0], spans[k, S_C0 + a, 1] = starts[v], ends[v]
        if not ok:
            break
        spans[k, S_CENTER, 0], spans[k, S_CENTER, 1] = starts[t + 2], ends[t + 8]
        t += 9
        if _punct(buf, kinds, starts, t, 44):
            t += 1
        if t >= count or kinds[t] != NUMBER or flags[t] != 0 or not values[t] > 0:
            break
        out[k, 3] = values[t]
        spans[k, S_RADIUS, 0], spans[k, S_RADIUS, 1] = starts[t], ends[t]
        t += 1
        seen_color, seen_finish, closed = False, False, False
        while t < count and ok:
            if _punct(buf, kinds, starts, t, 125):
                closed = True
                break
            if kinds[t] != WORD:
                ok = False
            elif ids[t] == W_COLOR and not seen_color:
                seen_color = True
                c = t
                braced = t + 1 < count and _punct(buf, kinds, starts, t + 1, 123)
                r = t + 2 if braced else t + 1
                if r + 7 >= count or kinds[r] != WORD or ids[r] != W_RGB or not _punct(buf, kinds, starts, r + 1, 60):
                    ok = False
                    break
                for a in range(3):
                    v = r + 2 + 2 * a
                    if kinds[v] != NUMBER or flags[v] != 0 or not values[v] >= 0 \
                            or not _punct(buf, kinds, starts, v + 1, 44 if a < 2 else 62):
                        ok = False
                        break
                    out[k, 4 + a] = values[v]
                    spans[k, S_R0 + a, 0], spans[k, S_R0 + a, 1] = starts[v], ends[v]
                if not ok:
                    break
                spans[k, S_RGB, 0], spans[k, S_RGB, 1] = starts[r + 1], ends[r + 7]
                t = r + 8
                if braced:
                    if t >= count or not _punct(buf, kinds, starts, t, 125):
                        ok = False
                        break
                    t += 1
                spans[k, S_COLOR, 0], spans[k, S_COLOR, 1] = starts[c], ends[t - 1]
            elif ids[t] == W_FINISH and not seen_finish:
                seen_finish = True
                f = t
                if t + 1 >= count or not _punct(buf, kinds, starts, t + 1, 123):
                    ok = False
                    break
                t += 2
                while t + 1 < count and kinds[t] == WORD and W_FIELDS <= ids[t] < W_FIELDS + 7:
                    slot = S_F0 + ids[t] - W_FIELDS
                    v = t + 1
                    if spans[k, slot, 0] >= 0 or kinds[v] != NUMBER or flags[v] != 0:
                        ok = False
                        break
                    value = values[v]
                    # index and phong_size > 0, the others >= 0 (their slots: 3 and 5)
                    if not (value > 0 if slot - S_F0 in (3, 5) else value >= 0):
                        ok = False
                        break
                    out[k, 7 + slot - S_F0] = value
                    spans[k, slot, 0], spans[k, slot, 1] = starts[v], ends[v]
                    t += 2
                if not ok or t >= count or not _punct(buf, kinds, starts, t, 125):
                    ok = False
                    break
                spans[k, S_FINISH, 0], spans[k, S_FINISH, 1] = starts[f], ends[t]
                t += 1
            else:
                ok = False
        if not ok or not closed:
            t = s
            for slot in range(SLOTS):               # leave the sphere as it was found
                spans[k, slot, 0] = -1
                spans[k, slot, 1] = -1
            break
        spans[k, S_SPHERE, 0], spans[k, S_SPHERE, 1] = starts[s], ends[t]
        t += 1
        k += 1
    return t, k - k0
