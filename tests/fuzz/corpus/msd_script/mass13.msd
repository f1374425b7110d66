# A 13-D mass (the space of the report's evolving scale, §5.3.2): one mobile mass on a
# spring to a fixed centre, with 13 zero-stiffness tangential links, one along each axis,
# that damp its motion like a viscous medium (§4.4.3). The mass sits at (1, ..., 1), so
# each tangential link's length |x_k - 0| stays away from zero while it rings.
dims 13
mass centre fixed 1 0 0 0 0 0 0 0 0 0 0 0 0 0
mass m mobile 1 1 1 1 1 1 1 1 1 1 1 1 1 1
link spring centre m 0.05 0
tLink visc centre m 0 0.002 1 0 0 0 0 0 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 1 0 0 0 0 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 1 0 0 0 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 1 0 0 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 1 0 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 1 0 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 1 0 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 1 0 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 0 1 0 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 0 0 1 0 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 0 0 0 1 0 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 0 0 0 0 1 0
tLink visc centre m 0 0.002 0 0 0 0 0 0 0 0 0 0 0 0 1
forceN 1 m 0.05
forceN 7 m -0.03
forceN 13 m 0.02
at 1000 forceN 4 m 0.04
