// linear.mdl written by hand with Faust's mi.lib (the test's reference, faust -double).
// Inputs: the forces on m1 and m3 (frcInput in1, in2). Outputs: the positions of m2 and o
// (posOutput out1, out2), then the force m1 receives (frcOutput out3).
import("stdfaust.lib");

K = 0.05;
Z = K / 50 + 0.0005;
M2 = (1 + 2) * 0.5;
Ka = 0.02;

// link forces (each link: the force on its first mass, then on its second) -> mass inputs;
// the last output carries m1's force through to the end.
RoutingLinkToMass(s1a, s1b, s2a, s2b, d1a, d1b, sda, sdb, sd2a, sd2b, s3a, s3b, swa, swb, f1,
                  f3) =
  s1a,
  sd2b,
  s1b + s2a + swb + f1,
  s2b + d1a + sda,
  sdb + s3b,
  d1b + sd2a + s3a + f3,
  swa,
  s1b + s2a + swb + f1;

masses = mi.ground(0),
         (_, 0 : mi.posInput(0)),
         mi.mass(1, 0, 0, 0),
         mi.mass(M2, 0, 0, 0),
         mi.oscil(2, 0.03, 0.0008, 0, 0, -0.01),
         mi.mass(0.8, 0, 0, 0),
         mi.mass(0.5, 0.001, 0, 0),
         _;

RoutingMassToLink(g, p, m1, m2, o, m3, w, f) =
  g, m1,  m1, m2,  m2, m3,  m2, o,  m3, p,  m3, o,  w, m1,
  m2, o, f;

links = mi.spring(K, 0, 0),
        mi.springDamper(Ka, Z, 0, 0),
        mi.damper(Z * 2, 0, 0),
        mi.spring(K * 0.5, 0, -0.01),
        mi.springDamper(0.04, 0.001, 0, 0),
        mi.spring(0.01, 0, -0.01),
        mi.springDamper(0.02, 0.0002, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _, _) ~ par(i, 14, _)
          : par(i, 14, !), _, _, _;
