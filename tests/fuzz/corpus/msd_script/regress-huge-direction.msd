dims 2
mass a mobile 1 0 0
mass b fixed 1 1 0
tLink t a b 1e200 1e200 0.1 0.01
