dims 1
mass a mobile 1 0
mass b fixed 1 1
link l a b 0.1 0.01
at 10 forceX a 1
at 20 deleteLink 0
at 30 mass c mobile 1 2
