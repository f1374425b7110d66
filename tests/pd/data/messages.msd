# tests/pd/synth_messages.py: the model [msdsynth~] is sent msd messages to (dyadic values,
# exact in a Pd float).
dims 2
mass a fixed 1 0 0
mass m mobile 1 1 0.5
mass m mobile 2 2 0.25
link spring a 1 0.125 0.0625
link chain 1 2 0.25 0.03125 1 0 16
