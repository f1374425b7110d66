dims 1
mass a mobile 1 0
mass b fixed 1 1
link l a b 0.1 0.01
at 1 get massesPos 0 2147483647
at 2 get linksLengths 0 2147483646
get massesSpeeds 2147483647 2147483647
