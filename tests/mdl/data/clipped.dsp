// clipped.mdl written by hand with Faust's mi.lib (the test's reference, faust -double).
// Input: the force on a. Outputs: the positions of a, b and d, and the force on b.
import("stdfaust.lib");

RoutingLinkToMass(saa, sag, aba, abb, sbb, sbg, bcb, bcc, scc, scg, bwc, bwd, sdd, sdg, fa) =
  sag + sbg + scg + sdg,
  saa + aba + fa,
  abb + sbb + bcb,
  bcc + scc + bwc,
  bwd + sdd,
  abb + sbb + bcb;

masses = mi.ground(0), mi.mass(20, 0, 0, 0), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0),
         mi.mass(1, 0, 0, 0), _;

RoutingMassToLink(g, a, b, c, d, fb) =
  a, g,  a, b,  b, g,  b, c,  c, g,  c, d,  d, g,
  a, b, d, fb;

links = mi.nlSpringDamperClipped(0.001, 1, 0.02, 0.0001, 0, 0),
        mi.nlCollisionClipped(0.005, 1, 0.05, 0.0005, -0.3, 0, 0),
        mi.springDamper(0.004, 0.0002, 0, 0),
        mi.spring(0.01, 0, 0),
        mi.spring(0.003, 0, 0),
        mi.nlBow(0.01, 0.5, 1, 0, 0),
        mi.springDamper(0.002, 0.0001, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _, _, _) ~ par(i, 14, _)
          : par(i, 14, !), _, _, _, _;
