# Fig. 4.4 in 3-D: 16 masses on a helix around the z axis, each held at radius 1 from it
# by a normal link to a fixed mass on the axis (vector z: only the distance in the xy plane
# counts, eq. 4.24-4.26), and linked to the next one along the helix. Kicks along the circle
# and along z set it turning and sliding; it keeps its radius. `msdsynth play presets/examples/cylinder.msd
# --gui` shows it as a 3-D projection (right-drag turns it).
dims 3
Zmin -3
Zmax 3
mass axis fixed 1 0 0 0
mass h0 mobile 1 1.000000 0.000000 -2.000
mass h1 mobile 1 0.707107 0.707107 -1.750
mass h2 mobile 1 0.000000 1.000000 -1.500
mass h3 mobile 1 -0.707107 0.707107 -1.250
mass h4 mobile 1 -1.000000 0.000000 -1.000
mass h5 mobile 1 -0.707107 -0.707107 -0.750
mass h6 mobile 1 -0.000000 -1.000000 -0.500
mass h7 mobile 1 0.707107 -0.707107 -0.250
mass h8 mobile 1 1.000000 -0.000000 0.000
mass h9 mobile 1 0.707107 0.707107 0.250
mass h10 mobile 1 0.000000 1.000000 0.500
mass h11 mobile 1 -0.707107 0.707107 0.750
mass h12 mobile 1 -1.000000 0.000000 1.000
mass h13 mobile 1 -0.707107 -0.707107 1.250
mass h14 mobile 1 -0.000000 -1.000000 1.500
mass h15 mobile 1 0.707107 -0.707107 1.750
nLink radius axis h0 0.3 0.05 0 0 1
nLink radius axis h1 0.3 0.05 0 0 1
nLink radius axis h2 0.3 0.05 0 0 1
nLink radius axis h3 0.3 0.05 0 0 1
nLink radius axis h4 0.3 0.05 0 0 1
nLink radius axis h5 0.3 0.05 0 0 1
nLink radius axis h6 0.3 0.05 0 0 1
nLink radius axis h7 0.3 0.05 0 0 1
nLink radius axis h8 0.3 0.05 0 0 1
nLink radius axis h9 0.3 0.05 0 0 1
nLink radius axis h10 0.3 0.05 0 0 1
nLink radius axis h11 0.3 0.05 0 0 1
nLink radius axis h12 0.3 0.05 0 0 1
nLink radius axis h13 0.3 0.05 0 0 1
nLink radius axis h14 0.3 0.05 0 0 1
nLink radius axis h15 0.3 0.05 0 0 1
link helix h0 h1 0.05 0.005
link helix h1 h2 0.05 0.005
link helix h2 h3 0.05 0.005
link helix h3 h4 0.05 0.005
link helix h4 h5 0.05 0.005
link helix h5 h6 0.05 0.005
link helix h6 h7 0.05 0.005
link helix h7 h8 0.05 0.005
link helix h8 h9 0.05 0.005
link helix h9 h10 0.05 0.005
link helix h10 h11 0.05 0.005
link helix h11 h12 0.05 0.005
link helix h12 h13 0.05 0.005
link helix h13 h14 0.05 0.005
link helix h14 h15 0.05 0.005
at 20 speedY h0 0.02
at 20 speedY h8 0.02
at 20 speedY h4 -0.02
at 20 speedY h12 -0.02
at 60 speedZ h15 -0.01
