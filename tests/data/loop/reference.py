#!/usr/bin/python3
"""Independent re-implementation of docs/model.md §§14, 15.2, 17 for test_loop.cpp.

The one-joint duffing plant (m ddq + c dq + k q + k3 q^3 = Q + d) under sliding_mode with the
exact model, explicit Euler (10 steps of 1e-4 per period 1e-3), a disturbance (offset + sine +
step), sensor noise (SplitMix64 + Box-Muller, eq. 17.3) with a delay of 2 cycles, and actuator
saturation and rate limit (eq. 17.4). Written from the docs alone, not from the C++ code.
Writes reference.csv (t, q1, dq1, Q1, s1, ddq1_real of the first ROWS cycles, repr: round-trip doubles).

Run with Debian's interpreter: /usr/bin/python3 tests/data/loop/reference.py > tests/data/loop/reference.csv
The descriptor it models is DESCRIPTOR below (test_loop.cpp holds the same one).
"""
import math

M64 = (1 << 64) - 1
ROWS = 200
# plant
m, c, kk, k3 = 1.0, 0.3, -1.0, 1.0
# law
lam, K, phi = 20.0, 10.0, 0.05
# trajectory q1 = 0.5 sin(1.0 t)
A, W = 0.5, 1.0
# disturbance
OFF, DA, DW, DPH, TS, DV = 0.2, 0.5, 3.0, 0.1, 0.05, -0.7
# sensor
SEED, DELAY, SQ, SDQ = 7, 2, 1e-3, 2e-2
# actuator
QMAX, RATE = 1.5, 300.0
T, H, SUB = 1e-3, 1e-4, 10
q0, dq0 = 0.05, 0.0


def mix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def nu(k, ch, n=1):
    i = (k * 3 * n + ch) * 2
    u = [((mix((SEED + (i + j + 1) * 0x9E3779B97F4A7C15) & M64) >> 11) + 0.5) * 2.0 ** -53 for j in (0, 1)]
    return math.sqrt(-2.0 * math.log(u[0])) * math.cos(2.0 * math.pi * u[1])


def hh(q, dq):
    return c * dq + kk * q + k3 * q * q * q


def dist(t, kappa):
    d = OFF
    d += DA * math.sin(DW * t + DPH)
    if round(TS / T) <= kappa:
        d += DV
    return d


def main():
    q, dq = q0, dq0
    meas = {}
    prev = None
    print("t,q1,dq1,Q1,s1,ddq1_real")
    for k in range(ROWS):
        t = k * T
        sn, cs = math.sin(W * t), math.cos(W * t)
        qn, dqn, ddqn = A * sn, A * W * cs, -(A * (W * W) * sn)
        meas[k] = (q + SQ * nu(k, 0), dq + SDQ * nu(k, 1))
        qi, dqi = meas[k - DELAY] if k - DELAY >= 0 else (q0, dq0)
        e, de = qn - qi, dqn - dqi
        dq_r = dqn + lam * e
        ddq_r = ddqn + lam * de
        s = dqi - dq_r
        cmd = ddq_r - K * min(1.0, max(-1.0, s / phi))
        Q = m * cmd + hh(qi, dqi)
        Q = min(max(Q, -QMAX), QMAX)
        if k > 0:
            Q = min(max(Q, prev - RATE * T), prev + RATE * T)
        prev = Q
        row = [t, q, dq, Q, s]
        for i in range(SUB):
            ti = t + i * H
            a = ((Q + dist(ti, k)) - hh(q, dq)) / m
            q, dq = q + H * dq, dq + H * a
        # the end_of_cycle response at t_{k+1}, step index k + 1 (eq. 17.1)
        row.append(((Q + dist((k + 1) * T, k + 1)) - hh(q, dq)) / m)
        print(",".join(repr(v) for v in row))


main()
