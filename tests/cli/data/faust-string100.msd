# 100-mass string (scripts/make_faust_string.py 100); mi.lib twin: bench/engine/faust_string.py
dims 1
mass g0 fixed 1 0
mass m0 mobile 1 1
mass m1 mobile 1 2
mass m2 mobile 1 3
mass m3 mobile 1 4
mass m4 mobile 1 5
mass m5 mobile 1 6
mass m6 mobile 1 7
mass m7 mobile 1 8
mass m8 mobile 1 9
mass m9 mobile 1 10
mass m10 mobile 1 11
mass m11 mobile 1 12
mass m12 mobile 1 13
mass m13 mobile 1 14
mass m14 mobile 1 15
mass m15 mobile 1 16
mass m16 mobile 1 17
mass m17 mobile 1 18
mass m18 mobile 1 19
mass m19 mobile 1 20
mass m20 mobile 1 21
mass m21 mobile 1 22
mass m22 mobile 1 23
mass m23 mobile 1 24
mass m24 mobile 1 25
mass m25 mobile 1 26
mass m26 mobile 1 27
mass m27 mobile 1 28
mass m28 mobile 1 29
mass m29 mobile 1 30
mass m30 mobile 1 31
mass m31 mobile 1 32
mass m32 mobile 1 33
mass m33 mobile 1 34
mass m34 mobile 1 35
mass m35 mobile 1 36
mass m36 mobile 1 37
mass m37 mobile 1 38
mass m38 mobile 1 39
mass m39 mobile 1 40
mass m40 mobile 1 41
mass m41 mobile 1 42
mass m42 mobile 1 43
mass m43 mobile 1 44
mass m44 mobile 1 45
mass m45 mobile 1 46
mass m46 mobile 1 47
mass m47 mobile 1 48
mass m48 mobile 1 49
mass m49 mobile 1 50
mass m50 mobile 1 51
mass m51 mobile 1 52
mass m52 mobile 1 53
mass m53 mobile 1 54
mass m54 mobile 1 55
mass m55 mobile 1 56
mass m56 mobile 1 57
mass m57 mobile 1 58
mass m58 mobile 1 59
mass m59 mobile 1 60
mass m60 mobile 1 61
mass m61 mobile 1 62
mass m62 mobile 1 63
mass m63 mobile 1 64
mass m64 mobile 1 65
mass m65 mobile 1 66
mass m66 mobile 1 67
mass m67 mobile 1 68
mass m68 mobile 1 69
mass m69 mobile 1 70
mass m70 mobile 1 71
mass m71 mobile 1 72
mass m72 mobile 1 73
mass m73 mobile 1 74
mass m74 mobile 1 75
mass m75 mobile 1 76
mass m76 mobile 1 77
mass m77 mobile 1 78
mass m78 mobile 1 79
mass m79 mobile 1 80
mass m80 mobile 1 81
mass m81 mobile 1 82
mass m82 mobile 1 83
mass m83 mobile 1 84
mass m84 mobile 1 85
mass m85 mobile 1 86
mass m86 mobile 1 87
mass m87 mobile 1 88
mass m88 mobile 1 89
mass m89 mobile 1 90
mass m90 mobile 1 91
mass m91 mobile 1 92
mass m92 mobile 1 93
mass m93 mobile 1 94
mass m94 mobile 1 95
mass m95 mobile 1 96
mass m96 mobile 1 97
mass m97 mobile 1 98
mass m98 mobile 1 99
mass m99 mobile 1 100
mass g1 fixed 1 101
link s0 g0 m0 0.3 0.002
link s1 m0 m1 0.3 0.002
link s2 m1 m2 0.3 0.002
link s3 m2 m3 0.3 0.002
link s4 m3 m4 0.3 0.002
link s5 m4 m5 0.3 0.002
link s6 m5 m6 0.3 0.002
link s7 m6 m7 0.3 0.002
link s8 m7 m8 0.3 0.002
link s9 m8 m9 0.3 0.002
link s10 m9 m10 0.3 0.002
link s11 m10 m11 0.3 0.002
link s12 m11 m12 0.3 0.002
link s13 m12 m13 0.3 0.002
link s14 m13 m14 0.3 0.002
link s15 m14 m15 0.3 0.002
link s16 m15 m16 0.3 0.002
link s17 m16 m17 0.3 0.002
link s18 m17 m18 0.3 0.002
link s19 m18 m19 0.3 0.002
link s20 m19 m20 0.3 0.002
link s21 m20 m21 0.3 0.002
link s22 m21 m22 0.3 0.002
link s23 m22 m23 0.3 0.002
link s24 m23 m24 0.3 0.002
link s25 m24 m25 0.3 0.002
link s26 m25 m26 0.3 0.002
link s27 m26 m27 0.3 0.002
link s28 m27 m28 0.3 0.002
link s29 m28 m29 0.3 0.002
link s30 m29 m30 0.3 0.002
link s31 m30 m31 0.3 0.002
link s32 m31 m32 0.3 0.002
link s33 m32 m33 0.3 0.002
link s34 m33 m34 0.3 0.002
link s35 m34 m35 0.3 0.002
link s36 m35 m36 0.3 0.002
link s37 m36 m37 0.3 0.002
link s38 m37 m38 0.3 0.002
link s39 m38 m39 0.3 0.002
link s40 m39 m40 0.3 0.002
link s41 m40 m41 0.3 0.002
link s42 m41 m42 0.3 0.002
link s43 m42 m43 0.3 0.002
link s44 m43 m44 0.3 0.002
link s45 m44 m45 0.3 0.002
link s46 m45 m46 0.3 0.002
link s47 m46 m47 0.3 0.002
link s48 m47 m48 0.3 0.002
link s49 m48 m49 0.3 0.002
link s50 m49 m50 0.3 0.002
link s51 m50 m51 0.3 0.002
link s52 m51 m52 0.3 0.002
link s53 m52 m53 0.3 0.002
link s54 m53 m54 0.3 0.002
link s55 m54 m55 0.3 0.002
link s56 m55 m56 0.3 0.002
link s57 m56 m57 0.3 0.002
link s58 m57 m58 0.3 0.002
link s59 m58 m59 0.3 0.002
link s60 m59 m60 0.3 0.002
link s61 m60 m61 0.3 0.002
link s62 m61 m62 0.3 0.002
link s63 m62 m63 0.3 0.002
link s64 m63 m64 0.3 0.002
link s65 m64 m65 0.3 0.002
link s66 m65 m66 0.3 0.002
link s67 m66 m67 0.3 0.002
link s68 m67 m68 0.3 0.002
link s69 m68 m69 0.3 0.002
link s70 m69 m70 0.3 0.002
link s71 m70 m71 0.3 0.002
link s72 m71 m72 0.3 0.002
link s73 m72 m73 0.3 0.002
link s74 m73 m74 0.3 0.002
link s75 m74 m75 0.3 0.002
link s76 m75 m76 0.3 0.002
link s77 m76 m77 0.3 0.002
link s78 m77 m78 0.3 0.002
link s79 m78 m79 0.3 0.002
link s80 m79 m80 0.3 0.002
link s81 m80 m81 0.3 0.002
link s82 m81 m82 0.3 0.002
link s83 m82 m83 0.3 0.002
link s84 m83 m84 0.3 0.002
link s85 m84 m85 0.3 0.002
link s86 m85 m86 0.3 0.002
link s87 m86 m87 0.3 0.002
link s88 m87 m88 0.3 0.002
link s89 m88 m89 0.3 0.002
link s90 m89 m90 0.3 0.002
link s91 m90 m91 0.3 0.002
link s92 m91 m92 0.3 0.002
link s93 m92 m93 0.3 0.002
link s94 m93 m94 0.3 0.002
link s95 m94 m95 0.3 0.002
link s96 m95 m96 0.3 0.002
link s97 m96 m97 0.3 0.002
link s98 m97 m98 0.3 0.002
link s99 m98 m99 0.3 0.002
link s100 m99 g1 0.3 0.002
at 0 forceX m7 0.01
