 -c
c
-