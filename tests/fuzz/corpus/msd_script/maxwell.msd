# A series link (sLink, the Maxwell element of perspective 6.2) beside a plain spring: the
# standard linear solid. Mass m hangs on a plain spring K = 0.01 without damping and on a
# series link K = 0.04, D = 0.28 (tau = D / K = 7 ticks) to the fixed mass g. Pulled to 1.5,
# it rings and dies away, though no link damps on its own: only the series link's damper
# takes energy. It comes to rest at 1, the plain spring's rest length: the series link
# holds no force at rest.
dims 1
mass g fixed 1 0
mass m mobile 1 1
link spring g m 0.01 0
sLink maxwell g m 0.04 0.28
posX m 1.5
