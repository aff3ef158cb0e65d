#!/usr/bin/python3
"""Eq. 17.3 (docs/model.md) by hand: the golden values of test_loop.cpp LoopNoise (run: /usr/bin/python3 tests/data/loop/noise_values.py)."""
import math
M=(1<<64)-1
def mix(z):
    z=((z^(z>>30))*0xBF58476D1CE4E5B9)&M
    z=((z^(z>>27))*0x94D049BB133111EB)&M
    return z^(z>>31)
def out(S,i): return mix((S+(i+1)*0x9E3779B97F4A7C15)&M)
def u(z): return ((z>>11)+0.5)*2.0**-53
def nu(S,k,c,n):
    i=((k*3*n+c)*2)&M
    u0=u(out(S,i)); u1=u(out(S,(i+1)&M))
    return math.sqrt(-2*math.log(u0))*math.cos(2*math.pi*u1)
cases=[(0,0,0,1),(0,0,1,1),(0,0,2,1),(1,0,0,1),(1,7,2,2),(2**63-1,0,0,1),(2**63-1,123456789,5,2),(42,10**12,3,2),(12345,2**40+3,1,1),(0,1,0,3)]
for S,k,c,n in cases:
    print("{%dULL, %dL, %d, %d, %.17g}," % (S,k,c,n,nu(S,k,c,n)))
print(hex(out(0,0)), hex(out(1234567,0)))
