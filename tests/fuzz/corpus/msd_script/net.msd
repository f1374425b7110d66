# A 2-D net: 5 x 5 masses one apart, the four corners fixed, plain links along the rows
# and columns (K = 0.2, D = 0.01, M = 1). A kick in y at the centre and one in x beside it.
dims 2
mass n00 fixed 1 0 0
mass n01 mobile 1 1 0
mass n02 mobile 1 2 0
mass n03 mobile 1 3 0
mass n04 fixed 1 4 0
mass n10 mobile 1 0 1
mass n11 mobile 1 1 1
mass n12 mobile 1 2 1
mass n13 mobile 1 3 1
mass n14 mobile 1 4 1
mass n20 mobile 1 0 2
mass n21 mobile 1 1 2
mass n22 mobile 1 2 2
mass n23 mobile 1 3 2
mass n24 mobile 1 4 2
mass n30 mobile 1 0 3
mass n31 mobile 1 1 3
mass n32 mobile 1 2 3
mass n33 mobile 1 3 3
mass n34 mobile 1 4 3
mass n40 fixed 1 0 4
mass n41 mobile 1 1 4
mass n42 mobile 1 2 4
mass n43 mobile 1 3 4
mass n44 fixed 1 4 4
link row n00 n01 0.2 0.01
link col n00 n10 0.2 0.01
link row n01 n02 0.2 0.01
link col n01 n11 0.2 0.01
link row n02 n03 0.2 0.01
link col n02 n12 0.2 0.01
link row n03 n04 0.2 0.01
link col n03 n13 0.2 0.01
link col n04 n14 0.2 0.01
link row n10 n11 0.2 0.01
link col n10 n20 0.2 0.01
link row n11 n12 0.2 0.01
link col n11 n21 0.2 0.01
link row n12 n13 0.2 0.01
link col n12 n22 0.2 0.01
link row n13 n14 0.2 0.01
link col n13 n23 0.2 0.01
link col n14 n24 0.2 0.01
link row n20 n21 0.2 0.01
link col n20 n30 0.2 0.01
link row n21 n22 0.2 0.01
link col n21 n31 0.2 0.01
link row n22 n23 0.2 0.01
link col n22 n32 0.2 0.01
link row n23 n24 0.2 0.01
link col n23 n33 0.2 0.01
link col n24 n34 0.2 0.01
link row n30 n31 0.2 0.01
link col n30 n40 0.2 0.01
link row n31 n32 0.2 0.01
link col n31 n41 0.2 0.01
link row n32 n33 0.2 0.01
link col n32 n42 0.2 0.01
link row n33 n34 0.2 0.01
link col n33 n43 0.2 0.01
link col n34 n44 0.2 0.01
link row n40 n41 0.2 0.01
link row n41 n42 0.2 0.01
link row n42 n43 0.2 0.01
link row n43 n44 0.2 0.01
forceY n22 0.5
forceX n21 -0.3
# Stiffen the rows later: every link named 'row' at once.
at 300 setK row 0.4
