dims 3
mass a fixed 1 0 0 0
mass b mobile 1 1 1 0
sLink s a b 0.5 2 2 0.1 9
at 3 sLink t a b 1e6 1e-9
at 4 posX b 3
at 6 setD s 0
at 7 setPow s -1
at 9 reset
at 10 deleteLink s
