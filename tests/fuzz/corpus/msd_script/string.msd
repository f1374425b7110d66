# A 1-D string: 20 mobile masses between two fixed ends, plucked twice.
# K = 0.3 and D = 0.002 per link, M = 1: the lowest mode is at
# 2 asin(sqrt(K/M) sin(pi / 42)) ~ 0.041 rad per tick.
dims 1
mass end0 fixed 1 0
mass m1 mobile 1 1
mass m2 mobile 1 2
mass m3 mobile 1 3
mass m4 mobile 1 4
mass m5 mobile 1 5
mass m6 mobile 1 6
mass m7 mobile 1 7
mass m8 mobile 1 8
mass m9 mobile 1 9
mass m10 mobile 1 10
mass m11 mobile 1 11
mass m12 mobile 1 12
mass m13 mobile 1 13
mass m14 mobile 1 14
mass m15 mobile 1 15
mass m16 mobile 1 16
mass m17 mobile 1 17
mass m18 mobile 1 18
mass m19 mobile 1 19
mass m20 mobile 1 20
mass end1 fixed 1 21
link s end0 m1 0.3 0.002
link s m1 m2 0.3 0.002
link s m2 m3 0.3 0.002
link s m3 m4 0.3 0.002
link s m4 m5 0.3 0.002
link s m5 m6 0.3 0.002
link s m6 m7 0.3 0.002
link s m7 m8 0.3 0.002
link s m8 m9 0.3 0.002
link s m9 m10 0.3 0.002
link s m10 m11 0.3 0.002
link s m11 m12 0.3 0.002
link s m12 m13 0.3 0.002
link s m13 m14 0.3 0.002
link s m14 m15 0.3 0.002
link s m15 m16 0.3 0.002
link s m16 m17 0.3 0.002
link s m17 m18 0.3 0.002
link s m18 m19 0.3 0.002
link s m19 m20 0.3 0.002
link s m20 end1 0.3 0.002
# Pluck near one end, then near the other.
forceX m5 0.2
at 500 forceX m16 -0.2
